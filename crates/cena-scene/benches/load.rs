//! Loading per instance: the XML read, parsed and built into a scene, for
//! scenes of 10,000 and 100,000 sibling groups (a translate and a model
//! each, as `scripts/make-big.py DIR N flat` writes them), in both
//! dialects, and the same instances reached through an include named many
//! times (each include is parsed once). The 1,000,000-group figures and
//! peak memory are in docs/performance.md ("Huge scenes"), measured with
//! `/usr/bin/time -v`. Run with `cargo bench -p cena-scene --bench load`.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

/// The XML of `n` sibling groups in `dialect` (`world` or `scene`).
fn flat(n: usize, dialect: &str) -> String {
    let mut xml = format!("<{dialect}>");
    for i in 0..n {
        let (x, z) = ((i % 1000) as f32, (i / 1000) as f32);
        if dialect == "world" {
            let _ = write!(
                xml,
                "<group><transform><translate x=\"{x}\" y=\"0\" z=\"{z}\"/></transform>\
                 <models><model file=\"s.3d\"/></models></group>"
            );
        } else {
            let _ = write!(
                xml,
                "<group><translate x=\"{x}\" y=\"0\" z=\"{z}\"/>\
                 <models><model file=\"s.3d\"/></models></group>"
            );
        }
    }
    let _ = write!(xml, "</{dialect}>");
    xml
}

/// A folder with the one-triangle model, the flat scenes, and a scene that
/// includes a 1,000-group file `n / 1000` times.
struct Files {
    _dir: tempfile::TempDir,
    root: PathBuf,
}

impl Files {
    fn new() -> Files {
        let dir = tempfile::tempdir().expect("temp dir");
        let root = dir.path().to_path_buf();
        std::fs::write(
            root.join("s.3d"),
            "3\n1\n0 0 0 0 1 0 0 0\n1 0 0 0 1 0 1 0\n0 0 1 0 1 0 0 1\n0 1 2\n",
        )
        .expect("model written");
        std::fs::write(root.join("part.xml"), flat(1000, "world")).expect("include written");
        Files { _dir: dir, root }
    }

    fn scene(&self, name: &str, text: &str) -> PathBuf {
        let path = self.root.join(name);
        std::fs::write(&path, text).expect("scene written");
        path
    }

    fn include_scene(&self, n: usize) -> PathBuf {
        let mut xml = String::from("<world>");
        for _ in 0..n / 1000 {
            xml.push_str("<group><input file=\"part.xml\"/></group>");
        }
        xml.push_str("</world>");
        self.scene(&format!("include-{n}.xml"), &xml)
    }
}

fn bench_load(bencher: Bencher, path: &Path, n: usize) {
    let opts = cena_scene::LoadOptions { check_files: false };
    bencher.counter(ItemsCount::new(n)).bench(|| {
        let scene = cena_scene::load_with(path, &opts).expect("bench scene loads");
        assert_eq!(scene.nodes.iter().map(|g| g.models.len()).sum::<usize>(), n);
        scene
    });
}

#[divan::bench(args = [10_000, 100_000], sample_count = 10)]
fn flat_world(bencher: Bencher, n: usize) {
    let files = Files::new();
    let path = files.scene("flat.xml", &flat(n, "world"));
    bench_load(bencher, &path, n);
}

#[divan::bench(args = [10_000, 100_000], sample_count = 10)]
fn flat_2021(bencher: Bencher, n: usize) {
    let files = Files::new();
    let path = files.scene("flat.xml", &flat(n, "scene"));
    bench_load(bencher, &path, n);
}

#[divan::bench(args = [10_000, 100_000], sample_count = 10)]
fn included(bencher: Bencher, n: usize) {
    let files = Files::new();
    let path = files.include_scene(n);
    bench_load(bencher, &path, n);
}
