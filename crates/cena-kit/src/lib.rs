//! What a course kit says, read without a file system so the browser and
//! `cena conformance` share it: the generator commands in a scene's XML
//! comments and in the test's scripts ([`commands`], [`scripts`]), which
//! command makes which `<model>` ([`pairing`]), commands whose numbers are
//! in the wrong order ([`reorder`]), and the generator's own words
//! ([`words`]: words into a [`cena_mesh::Shape`]).
//!
//! Every file is read through a [`cena_source::Source`]: the disk for
//! conformance ([`cena_source::Disk`]), the dropped or fetched files on a
//! web page ([`cena_source::Memory`]). [`missing_models`] is the one call
//! the browser needs: the models a scene names that the files lack, made
//! by cena's generator exactly as conformance makes them, with the same
//! notes.
//!
//! ```
//! use cena_scene::LoadOptions;
//! use cena_source::Memory;
//! use std::path::Path;
//! use std::sync::Arc;
//!
//! let xml = "<world><group><models>\n\
//!            <model file=\"sphere_1_10_10.3d\"/> \
//!            <!-- generator sphere 1 10 10 sphere_1_10_10.3d -->\n\
//!            </models></group></world>";
//! let mut files = Memory::new();
//! files.insert("test_1_1.xml", xml.as_bytes().to_vec());
//! let files = Arc::new(files);
//! let opts = LoadOptions { check_files: false };
//! let scene = cena_scene::load_from(files.clone(), Path::new("test_1_1.xml"), &opts).unwrap();
//! let made = cena_kit::missing_models(files.as_ref(), &scene, xml);
//! assert_eq!(made.len(), 1);
//! assert_eq!(made[0].path, Path::new("sphere_1_10_10.3d"));
//! let mesh = made[0].mesh.as_ref().unwrap();
//! let mut bytes = Vec::new();
//! cena_mesh::formats::write_3d(mesh, &mut bytes).unwrap();
//! assert!(!bytes.is_empty());
//! ```

pub mod commands;
mod models;
pub mod pairing;
pub mod reorder;
pub mod scripts;
pub mod words;

pub use commands::GeneratorCommand;
pub use models::{How, KitError, Made, Plan, Planned, make, missing_models, plan};
pub use words::{WordsError, build_mesh, build_pieces, is_patch_primitive, parse_shape};

/// An error's message followed by those of its sources, joined by `: `
/// (how the app prints an error chain), so a message reads the same
/// whichever side of the crate boundary it is made on.
pub(crate) fn full_message(e: &dyn std::error::Error) -> String {
    let mut out = e.to_string();
    let mut next = e.source();
    while let Some(s) = next {
        out.push_str(": ");
        out.push_str(&s.to_string());
        next = s.source();
    }
    out
}
