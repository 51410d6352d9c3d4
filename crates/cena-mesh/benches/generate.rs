//! Generation, writing and reading throughput (vertices per second) for the
//! issue's reference requests. Run with `cargo bench -p cena-mesh`.

use std::path::{Path, PathBuf};

use cena_mesh::formats::{read_3d, write_3d};
use cena_mesh::patch::parse_patch_file;
use cena_mesh::{Mesh, Shape};
use divan::Bencher;
use divan::counter::ItemsCount;

fn main() {
    divan::main();
}

const CASES: [&str; 4] = [
    "sphere 1 1000 1000",
    "box 1 500",
    "torus 1 0.3 1000 1000",
    "patch teapot.patch 100",
];

fn teapot() -> Option<PathBuf> {
    let p = cena_testkit::shared_dir().join("course/teapot.patch");
    p.exists().then_some(p)
}

fn shape(case: &str) -> Option<Shape> {
    Some(match case {
        "sphere 1 1000 1000" => Shape::Sphere {
            radius: 1.0,
            slices: 1000,
            stacks: 1000,
        },
        "box 1 500" => Shape::Box {
            x: 1.0,
            y: 1.0,
            z: 1.0,
            divisions: 500,
        },
        "torus 1 0.3 1000 1000" => Shape::Torus {
            major: 1.0,
            minor: 0.3,
            slices: 1000,
            stacks: 1000,
        },
        _ => match teapot() {
            Some(p) => Shape::Patch {
                patches: parse_patch_file(&p).ok()?,
                tessellation: 100,
            },
            None => {
                eprintln!("skipping the teapot: teapot.patch not found (set CENA_SHARED)");
                return None;
            }
        },
    })
}

fn mesh(case: &str) -> Option<Mesh> {
    shape(case).map(|s| s.build().expect("reference requests are valid"))
}

#[divan::bench(args = CASES, sample_count = 5, sample_size = 1)]
fn generate(bencher: Bencher, case: &str) {
    let Some(s) = shape(case) else { return };
    bencher
        .counter(ItemsCount::new(s.vertex_estimate() as usize))
        .bench(|| s.build().expect("valid"));
}

#[divan::bench(args = CASES, sample_count = 5, sample_size = 1)]
fn write_text(bencher: Bencher, case: &str) {
    let Some(m) = mesh(case) else { return };
    let mut out = Vec::with_capacity(128 << 20);
    bencher
        .counter(ItemsCount::new(m.vertices.len()))
        .bench_local(|| {
            out.clear();
            write_3d(&m, &mut out).expect("writing to memory");
            out.len()
        });
}

#[divan::bench(args = CASES, sample_count = 5, sample_size = 1)]
fn read_text(bencher: Bencher, case: &str) {
    let Some(m) = mesh(case) else { return };
    let mut bytes = Vec::new();
    write_3d(&m, &mut bytes).expect("writing to memory");
    bencher
        .counter(ItemsCount::new(m.vertices.len()))
        .counter(divan::counter::BytesCount::new(bytes.len()))
        .bench(|| read_3d(Path::new("bench.3d"), &bytes).expect("own output reads back"));
}
