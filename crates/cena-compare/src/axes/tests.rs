use super::*;
use image::Rgba;

const BLACK: Rgba<u8> = Rgba([0, 0, 0, 255]);
const WHITE: Rgba<u8> = Rgba([255, 255, 255, 255]);

/// A one-pixel line from `a` to `b`, as GL draws an aliased one.
fn line(img: &mut RgbaImage, a: (f64, f64), b: (f64, f64), c: Rgba<u8>) {
    let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as u32;
    for i in 0..=steps {
        let t = f64::from(i) / f64::from(steps.max(1));
        let x = (a.0 + (b.0 - a.0) * t).round();
        let y = (a.1 + (b.1 - a.1) * t).round();
        if x >= 0.0 && y >= 0.0 && (x as u32) < img.width() && (y as u32) < img.height() {
            img.put_pixel(x as u32, y as u32, c);
        }
    }
}

/// A wireframe-like picture: white lines, and the three axes if asked.
fn picture(axes: bool) -> RgbaImage {
    let mut img = RgbaImage::from_pixel(200, 200, BLACK);
    for k in 0..8 {
        let o = 40.0 + 15.0 * f64::from(k);
        line(&mut img, (o, 40.0), (o + 30.0, 160.0), WHITE);
        line(&mut img, (40.0, o), (160.0, o + 10.0), WHITE);
    }
    if axes {
        line(
            &mut img,
            (0.0, 140.0),
            (199.0, 60.0),
            Rgba([255, 0, 0, 255]),
        );
        line(
            &mut img,
            (100.0, 0.0),
            (100.0, 199.0),
            Rgba([0, 255, 0, 255]),
        );
        line(
            &mut img,
            (10.0, 20.0),
            (190.0, 180.0),
            Rgba([0, 0, 128, 255]),
        );
    }
    img
}

#[test]
fn axes_are_found_where_drawn_and_not_where_absent() {
    let with = detect_axes(&picture(true));
    assert!(with.shown, "{with:?}");
    assert_eq!(with.describe(), "yes (X Y Z)");
    let without = detect_axes(&picture(false));
    assert!(!without.shown, "{without:?}");
    assert_eq!(without.describe(), "no");
}

#[test]
fn two_axes_are_enough_when_one_is_seen_end_on() {
    let mut img = picture(false);
    line(
        &mut img,
        (0.0, 100.0),
        (199.0, 100.0),
        Rgba([230, 0, 0, 255]),
    );
    line(
        &mut img,
        (100.0, 0.0),
        (100.0, 199.0),
        Rgba([0, 230, 0, 255]),
    );
    let axes = detect_axes(&img);
    assert!(axes.shown, "{axes:?}");
    assert_eq!(axes.describe(), "yes (X Y)");
}

#[test]
fn filled_coloured_surfaces_are_not_axes() {
    let mut img = picture(false);
    for y in 30..150 {
        for x in 20..120 {
            img.put_pixel(x, y, Rgba([200, 20, 20, 255]));
            img.put_pixel(x + 60, y + 40, Rgba([10, 10, 180, 255]));
        }
    }
    let axes = detect_axes(&img);
    assert!(!axes.shown, "{axes:?}");
    // A real axis across the surfaces is still one.
    line(
        &mut img,
        (100.0, 0.0),
        (100.0, 199.0),
        Rgba([0, 255, 0, 255]),
    );
    line(&mut img, (0.0, 10.0), (199.0, 12.0), Rgba([255, 0, 0, 255]));
    let axes = detect_axes(&img);
    assert!(axes.shown, "{axes:?}");
}

#[test]
fn a_short_stub_is_not_an_axis_but_one_long_axis_is() {
    let mut img = picture(false);
    line(
        &mut img,
        (90.0, 90.0),
        (100.0, 95.0),
        Rgba([255, 0, 0, 255]),
    );
    assert!(!detect_axes(&img).shown);
    line(
        &mut img,
        (100.0, 0.0),
        (100.0, 199.0),
        Rgba([0, 255, 0, 255]),
    );
    let axes = detect_axes(&img);
    assert!(axes.shown, "{axes:?}");
}

#[test]
fn an_empty_picture_has_no_axes() {
    assert!(!detect_axes(&RgbaImage::new(0, 0)).shown);
    assert!(!detect_axes(&RgbaImage::from_pixel(3, 3, BLACK)).shown);
}

/// Every course reference shows its axes (test 4_6's Z axis hides behind
/// its ground), and its client area is 512x512.
#[test]
fn course_references_show_their_axes() {
    let Some(course) = cena_testkit::course() else {
        return;
    };
    let mut problems = Vec::new();
    let mut seen = 0;
    for phase in 1..=4 {
        let dir = course.join(format!("test_files_phase_{phase}"));
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        let mut files: Vec<_> = entries.flatten().map(|e| e.path()).collect();
        files.sort();
        for p in files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
        {
            seen += 1;
            let shot = crate::load_rgba(p).unwrap();
            let area = crate::find_client_area(&shot, 512, 512).unwrap();
            let axes = detect_axes(&area.crop_screenshot(&shot));
            eprintln!("{}: {area:?} axes {axes:?}", p.display());
            if !axes.shown {
                problems.push(format!("{}: axes {axes:?}", p.display()));
            }
            if (area.client_width, area.client_height) != (512, 512) {
                problems.push(format!("{}: area {area:?}", p.display()));
            }
        }
    }
    assert!(
        seen >= 17,
        "expected the 17 course references, found {seen}"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn wide_axes_count_too() {
    let mut img = picture(false);
    for d in -2i32..=2 {
        let o = f64::from(d);
        line(
            &mut img,
            (0.0, 100.0 + o),
            (199.0, 70.0 + o),
            Rgba([255, 0, 0, 255]),
        );
        line(
            &mut img,
            (100.0 + o, 0.0),
            (100.0 + o, 199.0),
            Rgba([0, 255, 0, 255]),
        );
    }
    let axes = detect_axes(&img);
    assert!(axes.shown, "{axes:?}");
}
