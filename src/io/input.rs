//! Reading the user's input files as text, with one message per way a path can be wrong: missing,
//! a folder, too large, or not UTF-8 text. Every reader (CSV, RON, ATB decks, GEBOD bodies) goes
//! through [`read_text`], so they all refuse the same things the same way (exit 2, naming the path).

use std::io::Read;
use std::path::Path;

use crate::{Error, Result};

/// Largest input file egress reads \[bytes\] (1 GiB): the largest real input, a 10 kHz test record of a
/// few seconds, is a few MB; a larger file is refused before it is read.
const MAX_INPUT_BYTES: u64 = 1 << 30;

/// The text of the file at `path`, or an input error naming `path` and what is wrong with it.
pub fn read_text(path: &Path) -> Result<String> {
    let name = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.is_dir() {
        return Err(Error::input(name, "is a folder, not a file"));
    }
    if meta.len() > MAX_INPUT_BYTES {
        return Err(Error::input(
            name,
            format!("file is {} bytes; egress reads input files up to {} bytes", meta.len(), MAX_INPUT_BYTES),
        ));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| Error::io(path, e))?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        Error::input_at(
            name,
            line,
            format!("not UTF-8 text (invalid byte at offset {at}); save the file as UTF-8"),
        )
    })
}

/// Refuse a list of input files (the tests of one campaign) that names one file twice, also under two
/// spellings (`t.csv` and `./t.csv`, or a link to it): each test would count twice in the fit.
pub fn refuse_same_file_twice(files: &[std::path::PathBuf]) -> Result<()> {
    let real: Vec<Option<std::path::PathBuf>> = files.iter().map(|p| std::fs::canonicalize(p).ok()).collect();
    for (i, r) in real.iter().enumerate() {
        let Some(r) = r else { continue };
        if let Some(j) = real[..i].iter().position(|o| o.as_ref() == Some(r)) {
            return Err(Error::input(
                files[i].display().to_string(),
                format!(
                    "given twice (also as argument {}, {}): each test of a campaign is given once",
                    j + 1,
                    files[j].display()
                ),
            ));
        }
    }
    Ok(())
}
