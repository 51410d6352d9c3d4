use super::*;
use image::Rgba;

const BORDER: Rgba<u8> = Rgba([50, 50, 50, 255]);
const TITLE: Rgba<u8> = Rgba([255, 255, 255, 255]);
const BLACK: Rgba<u8> = Rgba([0, 0, 0, 255]);

/// How a synthetic screenshot frames its client area.
#[derive(Clone, Copy)]
struct Frame {
    left_border: bool,
    right_border: bool,
    extra_right: u32,
    top_border: bool,
    title_rows: u32,
    bottom_border: bool,
    cut_bottom: u32,
    cut_left: u32,
}

const WINDOWS: Frame = Frame {
    left_border: true,
    right_border: true,
    extra_right: 0,
    top_border: true,
    title_rows: 30,
    bottom_border: true,
    cut_bottom: 0,
    cut_left: 0,
};

/// A client image with a distinct value in every pixel, so any offset
/// error shows up as a mismatch.
fn client(w: u32, h: u32) -> RgbaImage {
    RgbaImage::from_fn(w, h, |x, y| {
        Rgba([
            (x * 37 % 251) as u8,
            (y * 53 % 241) as u8,
            ((x + y) * 11 % 256) as u8,
            255,
        ])
    })
}

fn screenshot(c: &RgbaImage, f: Frame) -> RgbaImage {
    let (cw, ch) = c.dimensions();
    let lb = u32::from(f.left_border);
    let top = u32::from(f.top_border) + f.title_rows;
    let full_w = lb + cw + u32::from(f.right_border) + f.extra_right;
    let full_h = top + ch + u32::from(f.bottom_border);
    let mut full = RgbaImage::from_pixel(full_w, full_h, BLACK);
    for y in 0..full_h {
        for x in 0..full_w {
            let inner = (lb..lb + cw).contains(&x);
            let border = (f.left_border && x == 0)
                || (f.right_border && x == lb + cw)
                || (f.top_border && y == 0)
                || (f.bottom_border && y == top + ch);
            let p = if border {
                BORDER
            } else if !inner {
                BLACK
            } else if y >= top {
                *c.get_pixel(x - lb, y - top)
            } else if y == top / 2 && (10..40).contains(&x) {
                BLACK // the title text
            } else {
                TITLE
            };
            full.put_pixel(x, y, p);
        }
    }
    image::imageops::crop_imm(
        &full,
        f.cut_left,
        0,
        full_w - f.cut_left,
        full_h - f.cut_bottom,
    )
    .to_image()
}

/// Compares images without dumping them: the first differing pixel is
/// enough to see an offset error.
fn assert_same(got: &RgbaImage, want: &RgbaImage, what: &str) {
    assert_eq!(got.dimensions(), want.dimensions(), "{what}: size");
    let first = got
        .enumerate_pixels()
        .find(|(x, y, p)| *p != want.get_pixel(*x, *y));
    if let Some((x, y, p)) = first {
        panic!(
            "{what}: first difference at ({x}, {y}): {p:?} vs {:?}",
            want.get_pixel(x, y)
        );
    }
}

fn detect(f: Frame) -> (ClientArea, RgbaImage, RgbaImage) {
    let c = client(64, 48);
    let shot = screenshot(&c, f);
    let area = find_client_area(&shot, 64, 48).unwrap();
    (area, area.crop_screenshot(&shot), area.crop_render(&c))
}

#[test]
fn standard_window_gives_the_exact_client() {
    let (area, got, want) = detect(WINDOWS);
    assert_eq!((area.x, area.y, area.width, area.height), (1, 31, 64, 48));
    assert!(area.is_complete(64, 48));
    assert_same(&got, &want, "crop");
}

#[test]
fn an_extra_black_column_on_the_right_is_ignored() {
    let (area, got, want) = detect(Frame {
        extra_right: 1,
        ..WINDOWS
    });
    assert_eq!((area.x, area.width), (1, 64));
    assert_same(&got, &want, "crop");
}

#[test]
fn a_missing_top_border_moves_the_client_up() {
    let (area, got, want) = detect(Frame {
        top_border: false,
        ..WINDOWS
    });
    assert_eq!(area.y, 30);
    assert_same(&got, &want, "crop");
}

#[test]
fn a_cut_bottom_leaves_a_shorter_visible_area() {
    for cut in [1, 3] {
        let (area, got, want) = detect(Frame {
            cut_bottom: cut,
            ..WINDOWS
        });
        assert_eq!(area.height, 48 + 1 - cut, "cut {cut}");
        assert!(!area.is_complete(64, 48) || cut == 1);
        assert_same(&got, &want, &format!("cut {cut}"));
    }
}

#[test]
fn a_missing_left_border_starts_at_column_zero() {
    let (area, got, want) = detect(Frame {
        cut_left: 1,
        ..WINDOWS
    });
    assert_eq!((area.x, area.width, area.client_x), (0, 64, 0));
    assert_same(&got, &want, "crop");
}

#[test]
fn a_window_cut_on_the_left_maps_to_the_clients_right_part() {
    let (area, got, want) = detect(Frame {
        cut_left: 4,
        ..WINDOWS
    });
    assert_eq!((area.x, area.width, area.client_x), (0, 61, 3));
    assert_same(&got, &want, "crop");
}

#[test]
fn an_image_of_the_expected_size_is_already_the_client() {
    let c = client(64, 48);
    let area = find_client_area(&c, 64, 48).unwrap();
    assert_same(&area.crop_screenshot(&c), &c, "whole");
}

#[test]
fn no_title_bar_is_an_error_that_says_what_was_expected() {
    let img = RgbaImage::from_pixel(70, 90, BLACK);
    let err = find_client_area(&img, 64, 48).unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("70x90") && msg.contains("64x48"), "{msg}");
}

#[test]
fn a_size_far_smaller_than_the_window_is_an_error_naming_both() {
    let shot = screenshot(&client(64, 48), WINDOWS);
    let e = find_client_area(&shot, 32, 32).expect_err("the window holds 64x48");
    let msg = e.to_string();
    assert!(msg.contains("64x") && msg.contains("32x32"), "{msg}");
    // A pixel or two of extra border is still the expected size.
    let near = Frame {
        extra_right: 1,
        ..WINDOWS
    };
    assert!(find_client_area(&screenshot(&client(64, 48), near), 64, 48).is_ok());
}
