//! Client-area detection on every course reference screenshot. Skips (with
//! a message) when the course folder is absent; see `CENA_SHARED`.

use std::path::{Path, PathBuf};

use cena_compare::{ClientArea, RgbaImage, find_client_area, load_rgba};

fn pngs(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            pngs(&p, out);
        } else if p.extension().is_some_and(|e| e == "png") {
            out.push(p);
        }
    }
}

fn light_fraction(img: &RgbaImage, y: u32) -> f64 {
    let light = (0..img.width())
        .filter(|&x| {
            let p = img.get_pixel(x, y).0;
            (u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2])) / 3 >= 200
        })
        .count();
    light as f64 / f64::from(img.width())
}

fn is(p: [u8; 4], main: usize) -> bool {
    (0..3).all(|k| if k == main { p[k] > 90 } else { p[k] < 60 })
}

/// The column holding the most pure-green pixels: the Y axis, which every
/// course camera (looking at the origin with up = Y) puts at the centre.
fn green_column(img: &RgbaImage) -> u32 {
    (0..img.width())
        .max_by_key(|&x| {
            (0..img.height())
                .filter(|&y| is(img.get_pixel(x, y).0, 1))
                .count()
        })
        .unwrap()
}

/// Least-squares line y = a·x + b through the pixels of one axis colour.
fn fit(img: &RgbaImage, main: usize) -> Option<(f64, f64)> {
    let pts: Vec<(f64, f64)> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| is(p.0, main))
        .map(|(x, y, _)| (f64::from(x), f64::from(y)))
        .collect();
    if pts.len() < 100 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let a = sxy / sxx;
    Some((a, my - a * mx))
}

#[test]
fn every_reference_has_its_client_area_found() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let mut files = Vec::new();
    pngs(&course, &mut files);
    assert!(
        files.len() >= 17,
        "expected the 17 course references, found {}",
        files.len()
    );
    let mut problems = Vec::new();
    for path in &files {
        let shot = load_rgba(path).unwrap();
        let area: ClientArea = find_client_area(&shot, 512, 512).unwrap();
        let crop = area.crop_screenshot(&shot);
        let name = path.file_name().unwrap().to_string_lossy();
        eprintln!("{name}: {}x{} -> {area:?}", shot.width(), shot.height());
        let mut check = |ok: bool, what: String| {
            if !ok {
                problems.push(format!("{name} {area:?}: {what}"));
            }
        };
        check(area.width == 512, format!("width {}", area.width));
        check(
            area.height >= 508,
            format!("only {} rows visible", area.height),
        );
        check(
            light_fraction(&crop, 0) < 0.35,
            "first client row is title-bar coloured".into(),
        );
        check(
            light_fraction(&shot, area.y - 1) >= 0.35,
            "the row above the client area is not title bar".into(),
        );
        let g = green_column(&crop);
        check(g == 255, format!("green Y axis at column {g}, not 255"));
        // Wireframe scenes: the X and Y axes cross at the projected origin,
        // the centre of the 512x512 client area.
        if name.starts_with("test_")
            && let (Some(r), Some(b)) = (fit(&crop, 0), fit(&crop, 2))
        {
            let x = (b.1 - r.1) / (r.0 - b.0);
            let y = r.0 * x + r.1;
            check(
                (x - 255.5).abs() <= 1.0 && (y - 255.5).abs() <= 1.0,
                format!("red and blue axes cross at ({x:.1}, {y:.1}), not the centre"),
            );
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
