//! Loads a scene file and evaluates it once, printing where the time went:
//! the scale measurement of docs/performance.md ("Huge scenes"), without
//! the app's output or a GPU. Peak memory comes from `/usr/bin/time -v`:
//!
//! ```sh
//! cargo build --release -p cena-scene --example load_eval
//! /usr/bin/time -v target/release/examples/load_eval /tmp/big/big-1000000-flat.xml
//! ```

use std::time::Instant;

fn main() {
    let Some(path) = std::env::args_os().nth(1) else {
        eprintln!("usage: load_eval SCENE.xml");
        std::process::exit(2);
    };
    let start = Instant::now();
    let mut stats = cena_scene::LoadStats::default();
    let opts = cena_scene::LoadOptions { check_files: false };
    let scene = match cena_scene::load_with_stats(
        path.as_ref(),
        &opts,
        &cena_scene::Limits::process_default(),
        &mut stats,
    ) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {}", e.render());
            std::process::exit(1);
        }
    };
    let loaded = start.elapsed();
    let peak_loaded = peak_mib();
    let eval_start = Instant::now();
    let instances = scene.world_transforms(0.0);
    let eval = eval_start.elapsed();
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1000.0;
    println!(
        "read {:.1} ms, parse {:.1} ms, build {:.1} ms, evaluate {:.1} ms; \
         load + evaluate {:.1} ms ({} groups, {} instances)",
        ms(stats.read),
        ms(stats.parse),
        ms(stats.build),
        ms(eval),
        ms(loaded + eval),
        stats.groups,
        instances.len()
    );
    if let (Some(a), Some(b)) = (peak_loaded, peak_mib()) {
        println!("peak resident: {a} MiB after loading, {b} MiB after evaluating");
    }
    // The process ends here: freeing a million nodes one by one is no part
    // of loading (the app exits the same way).
    std::mem::forget(scene);
}

/// The process's peak resident memory so far (Linux's `VmHWM`), in MiB.
fn peak_mib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024)
}
