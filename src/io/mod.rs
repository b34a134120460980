//! Reading and writing the user's files: input text (`input`), RON with file/line/column errors (`ron`),
//! the CSV contract (`testdata`), outputs written whole or not at all (`write`).

pub mod input;
pub mod ron;
pub mod temp_name;
pub mod testdata;
pub mod write;
