//! `.3d` files whose normals or texture coordinates are infinite or NaN,
//! in every spelling C libraries, MSVC, Java and .NET print (issue 17):
//! they load through `read_model`, the path the renderer takes, with the
//! normals repaired from their triangles and the texture coordinates read
//! as 0, and one warning for each kind giving the count and the place of
//! the first. The files are in `tests/lenient/`; its `EXPECTED` table lists
//! every warning each gives (the `.xml` rows are checked by `cena-scene`).

use std::fmt::Debug;
use std::path::{Path, PathBuf};

use cena_testkit::lenient;
use std::sync::{Arc, Mutex};

use tracing::field::{Field, Visit};
use tracing::span::{Attributes, Id, Record};
use tracing::{Event, Level, Metadata};

fn corpus() -> PathBuf {
    lenient::corpus()
}

/// Collects the messages of warnings (and errors) logged while it is the
/// thread's subscriber: how the readers report to the engine.
#[derive(Clone, Default)]
struct Capture(Arc<Mutex<Vec<String>>>);

struct Message(String);

impl Visit for Message {
    fn record_debug(&mut self, field: &Field, value: &dyn Debug) {
        if field.name() == "message" {
            self.0 = format!("{value:?}");
        }
    }
}

impl tracing::Subscriber for Capture {
    fn enabled(&self, metadata: &Metadata<'_>) -> bool {
        *metadata.level() <= Level::WARN
    }
    fn new_span(&self, _: &Attributes<'_>) -> Id {
        Id::from_u64(1)
    }
    fn record(&self, _: &Id, _: &Record<'_>) {}
    fn record_follows_from(&self, _: &Id, _: &Id) {}
    fn event(&self, event: &Event<'_>) {
        let mut m = Message(String::new());
        event.record(&mut m);
        self.0.lock().expect("not poisoned").push(m.0);
    }
    fn enter(&self, _: &Id) {}
    fn exit(&self, _: &Id) {}
}

/// Reads `path` with `read_model`, returning the mesh and the warnings.
fn read_logged(path: &Path) -> (Result<cena_mesh::Mesh, String>, Vec<String>) {
    let capture = Capture::default();
    let mesh = tracing::subscriber::with_default(capture.clone(), || {
        cena_mesh::read_model(path).map_err(|e| e.to_string())
    });
    let warnings = capture.0.lock().expect("not poisoned").clone();
    (mesh, warnings)
}

#[test]
fn every_lenient_model_loads_finite_with_exactly_its_warnings() {
    // The `.3d` rows; the `.xml` ones are cena-scene's.
    let rows: Vec<_> = lenient::expected()
        .into_iter()
        .filter(|r| r.file.ends_with(".3d"))
        .collect();
    let mut files = lenient::files(".3d");
    files.retain(|n| n != "tri.3d");
    assert!(files.len() >= 6, "the corpus shrank: {files:?}");
    let mut problems = Vec::new();
    for file in &files {
        let path = corpus().join(file);
        let (mesh, got) = read_logged(&path);
        let mesh = match mesh {
            Ok(m) => m,
            Err(e) => {
                problems.push(format!("{file}: did not load: {e}"));
                continue;
            }
        };
        for (i, v) in mesh.vertices.iter().enumerate() {
            let finite = v.position.iter().chain(&v.normal).chain(&v.uv);
            if !finite.into_iter().all(|c| c.is_finite()) {
                problems.push(format!("{file}: vertex {i} is not finite: {v:?}"));
            }
            // Every model here is flat, facing +Y.
            if v.normal != [0.0, 1.0, 0.0] {
                problems.push(format!("{file}: vertex {i} normal {:?}", v.normal));
            }
        }
        let place = |at: &str| format!("{}:{at}: ", path.display());
        problems.extend(lenient::mismatch(file, &rows, &got, place));
    }
    problems.extend(lenient::missing_files(&rows));
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}

#[test]
fn non_finite_texture_coordinates_read_as_zero_and_the_rest_is_kept() {
    let (mesh, _) = read_logged(&corpus().join("3d_native_bom_crlf_uvs.3d"));
    let uv: Vec<[f32; 2]> = mesh.unwrap().vertices.iter().map(|v| v.uv).collect();
    assert_eq!(uv, [[0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]);
}

#[test]
fn a_non_finite_position_is_still_an_error_at_its_place() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad");
    let (mesh, _) = read_logged(&dir.join("3d_native_msvc_position.3d"));
    let e = mesh.unwrap_err();
    assert!(
        e.ends_with(
            "3d_native_msvc_position.3d:3:3: expected y (a finite number), found '-1.#IND'"
        ),
        "{e}"
    );
}
