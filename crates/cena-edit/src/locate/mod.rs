//! Finding elements in a file's text through roxmltree's source ranges,
//! and turning an [`Edit`](crate::Edit) into one text splice.
//!
//! A file is first repaired the loader's length-keeping way
//! ([`repair`](mod@repair)) and parsed ([`parse`](mod@parse)); elements
//! are found in the tree ([`find`](mod@find)); an edit is planned
//! ([`plan`](mod@plan)) into a splice built by the attribute, transform
//! and layout builders ([`attrs`](mod@attrs), [`transform`](mod@transform),
//! [`layout`](mod@layout)).

mod attrs;
mod find;
mod layout;
mod parse;
mod plan;
mod repair;
mod transform;

pub(crate) use attrs::escape;
pub(crate) use find::{elements, find, groups, includes, named};
pub use parse::Dialect;
pub(crate) use parse::{dialect, parse};
pub(crate) use plan::plan;
