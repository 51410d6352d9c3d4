//! Models a drop lacks, made by cena's generator from the commands in the
//! scene's comments and scripts, exactly as `cena conformance` makes them
//! (cena-kit's [`cena_kit::missing_models`], the same function and notes).

use cena_mesh::ModelFormat;
use cena_scene::Scene;
use cena_source::{Memory, Source};

use crate::page::show_message;

/// Adds to `files` every model `probe` (the scene loaded without file
/// checks) names that they lack and that a command makes, with a note for
/// each on the page; a model no command makes stays missing, and the
/// checked load then reports it where the scene names it.
pub fn missing_models(files: &mut Memory, probe: &Scene) {
    let Ok(bytes) = files.read(&probe.source) else {
        return;
    };
    let xml = String::from_utf8_lossy(&bytes).into_owned();
    for made in cena_kit::missing_models(&*files, probe, &xml) {
        for note in &made.notes {
            show_message(note);
        }
        let mesh = match made.mesh {
            Ok(mesh) => mesh,
            Err(e) => {
                show_message(&format!("{}: not made: {e}", made.written));
                continue;
            }
        };
        let format = ModelFormat::from_path(&made.path).unwrap_or(ModelFormat::ThreeD);
        let mut out = Vec::new();
        if let Err(e) = cena_mesh::formats::encode_model(format, &mesh, &mut out) {
            show_message(&format!("{}: not made: {e}", made.written));
            continue;
        }
        let how = made.command.as_ref().map_or_else(
            || "its name".to_string(),
            |c| format!("{} ({})", c.spelled(), c.at()),
        );
        show_message(&format!(
            "note: {} was not among the files: made by cena's generator from {how}",
            made.written
        ));
        let bytes: std::sync::Arc<[u8]> = out.into();
        for alias in &made.aliases {
            files.insert(alias, bytes.clone());
        }
        files.insert(&made.path, bytes);
    }
}
