//! ATB interoperability: reading ATB decks ([`deck`], [`gebod`], [`body`], [`import`], checked at
//! their cards by [`origin`], written out by [`files`]) and comparing
//! a run with an ATB reference run ([`compare`]).
//!
//! ATB (the Articulated Total Body model, Calspan lineage) prints time histories in its own terms;
//! egress writes the same quantities as `atb_channels.csv` ([`crate::outputs::atb_channels`]) so
//! that a run and ATB's can be laid side by side, channel by channel.

pub mod body;
pub mod compare;
pub mod deck;
pub mod files;
pub mod gebod;
pub mod import;
pub mod origin;
