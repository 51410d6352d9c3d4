use super::*;
use image::Rgba;

const W: u32 = 40;

fn hline(y: u32, x0: u32, x1: u32) -> Mask {
    Mask::from_fn(W, W, |x, yy| yy == y && (x0..x1).contains(&x))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

#[test]
fn identical_lines_score_one() {
    let m = hline(10, 5, 30);
    let s = line_score(&m, &m, 2.0).unwrap();
    assert_eq!((s.precision, s.recall, s.f_score), (1.0, 1.0, 1.0));
    assert_eq!((s.ours_pixels, s.reference_pixels), (25, 25));
}

#[test]
fn a_line_two_pixels_off_still_matches_but_three_does_not() {
    let reference = hline(10, 5, 30);
    let s2 = line_score(&hline(12, 5, 30), &reference, 2.0).unwrap();
    assert!(close(s2.f_score, 1.0), "{s2:?}");
    let s3 = line_score(&hline(13, 5, 30), &reference, 2.0).unwrap();
    assert!(close(s3.f_score, 0.0), "{s3:?}");
}

#[test]
fn missing_half_the_reference_halves_recall_only() {
    let reference = hline(10, 0, 40);
    let ours = hline(10, 0, 20);
    let s = line_score(&ours, &reference, 2.0).unwrap();
    assert!(close(s.precision, 1.0), "{s:?}");
    // Pixels 0..22 of the reference have one of ours within 2 px.
    assert!(close(s.recall, 22.0 / 40.0), "{s:?}");
    let f = 2.0 * s.precision * s.recall / (s.precision + s.recall);
    assert!(close(s.f_score, f));
}

#[test]
fn extra_lines_lower_precision_only() {
    let reference = hline(10, 0, 20);
    let ours = Mask::from_fn(W, W, |x, y| (y == 10 || y == 30) && x < 20);
    let s = line_score(&ours, &reference, 2.0).unwrap();
    assert!(close(s.precision, 0.5) && close(s.recall, 1.0), "{s:?}");
}

#[test]
fn empty_sides_follow_the_stated_convention() {
    let empty = Mask::from_fn(W, W, |_, _| false);
    let line = hline(3, 0, 10);
    assert!(close(line_score(&empty, &empty, 2.0).unwrap().f_score, 1.0));
    let s = line_score(&empty, &line, 2.0).unwrap();
    assert!(close(s.precision, 1.0) && close(s.recall, 0.0) && close(s.f_score, 0.0));
    let s = line_score(&line, &empty, 2.0).unwrap();
    assert!(close(s.precision, 0.0) && close(s.f_score, 0.0));
}

#[test]
fn sizes_must_agree() {
    let a = Mask::from_fn(4, 4, |_, _| true);
    let b = Mask::from_fn(4, 5, |_, _| true);
    let err = line_score(&a, &b, 2.0).unwrap_err();
    assert_eq!(err.to_string(), "image sizes differ: 4x4 against 4x5");
    assert!(mask_iou(&a, &b).is_err());
}

#[test]
fn iou_of_overlapping_squares() {
    let a = Mask::from_fn(W, W, |x, y| x < 10 && y < 10);
    let b = Mask::from_fn(W, W, |x, y| (5..15).contains(&x) && y < 10);
    assert!(close(mask_iou(&a, &b).unwrap(), 50.0 / 150.0));
    let none = Mask::from_fn(W, W, |_, _| false);
    assert!(close(mask_iou(&none, &none).unwrap(), 1.0));
}

#[test]
fn mean_rgb_error_counts_only_inside_the_mask() {
    let a = RgbaImage::from_pixel(4, 4, Rgba([100, 100, 100, 255]));
    let mut b = RgbaImage::from_pixel(4, 4, Rgba([151, 100, 100, 255]));
    b.put_pixel(3, 3, Rgba([0, 0, 0, 255]));
    let within = Mask::from_fn(4, 4, |x, y| !(x == 3 && y == 3));
    let e = mean_rgb_error(&a, &b, &within).unwrap().unwrap();
    assert!(close(e, 51.0 / (3.0 * 255.0)), "{e}");
    let nothing = Mask::from_fn(4, 4, |_, _| false);
    assert_eq!(mean_rgb_error(&a, &b, &nothing).unwrap(), None);
}

#[test]
fn surface_score_of_shifted_discs() {
    let disc = |cx: f32| {
        RgbaImage::from_fn(W, W, |x, y| {
            let d = (x as f32 - cx).hypot(y as f32 - 20.0);
            if d < 10.0 {
                Rgba([200, 100, 50, 255])
            } else {
                Rgba([0, 0, 0, 255])
            }
        })
    };
    let same = surface_score(&disc(20.0), &disc(20.0)).unwrap();
    assert_eq!((same.iou, same.mean_rgb_error), (1.0, 0.0));
    let shifted = surface_score(&disc(22.0), &disc(20.0)).unwrap();
    assert!(shifted.iou > 0.7 && shifted.iou < 0.95, "{shifted:?}");
    assert_eq!(shifted.mean_rgb_error, 0.0);
    let apart = surface_score(&disc(8.0), &disc(31.0)).unwrap();
    assert_eq!((apart.iou, apart.mean_rgb_error), (0.0, 1.0));
    let black = RgbaImage::from_pixel(W, W, Rgba([0, 0, 0, 255]));
    let s = surface_score(&black, &black).unwrap();
    assert_eq!((s.iou, s.mean_rgb_error), (1.0, 0.0));
}

#[test]
fn dark_ambient_surfaces_count_as_covered() {
    // The ambient-only box of test 4_4: (0, 8, 18) must be in the mask.
    let img = RgbaImage::from_pixel(2, 2, Rgba([0, 8, 18, 255]));
    assert_eq!(Mask::non_black(&img, NON_BLACK_THRESHOLD).count(), 4);
}

#[test]
fn compare_reports_mean_max_and_fraction() {
    let a = RgbaImage::from_pixel(2, 2, Rgba([10, 10, 10, 255]));
    let mut b = a.clone();
    b.put_pixel(0, 0, Rgba([10, 10, 255, 0]));
    b.put_pixel(1, 1, Rgba([11, 10, 10, 255]));
    let s = compare(&a, &b).unwrap();
    assert!(close(s.mean_abs, 246.0 / (4.0 * 3.0 * 255.0)), "{s:?}");
    assert!(close(s.max_abs, 245.0 / 255.0));
    assert!(close(s.fraction_differing, 0.5));
    assert_eq!(s.pixels, 4);
    let s = compare_with_slack(&a, &b, 1).unwrap();
    assert!(
        close(s.fraction_differing, 0.25),
        "a 1/255 step is forgiven"
    );
    assert!(compare(&a, &RgbaImage::new(3, 2)).is_err());
}

#[test]
fn line_score_on_images_uses_the_line_threshold() {
    let reference = RgbaImage::from_fn(W, W, |x, y| {
        if y == 5 && x < 20 {
            Rgba([255, 255, 255, 255])
        } else {
            Rgba([0, 0, 0, 255])
        }
    });
    // A faint fringe below the threshold is not a line.
    let mut ours = reference.clone();
    ours.put_pixel(30, 30, Rgba([LINE_THRESHOLD, 0, 0, 255]));
    let s = line_score_images(&ours, &reference, 2.0).unwrap();
    assert_eq!(s.ours_pixels, 20);
    assert!(close(s.f_score, 1.0));
}
