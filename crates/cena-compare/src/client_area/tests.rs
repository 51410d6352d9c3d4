use super::*;
use crate::synthetic::{WindowStyle, client_offset, wrap};
use image::Rgba;

const BORDER: Rgba<u8> = Rgba([50, 50, 50, 255]);
const TITLE: Rgba<u8> = Rgba([255, 255, 255, 255]);
const BLACK: Rgba<u8> = Rgba([0, 0, 0, 255]);

/// How a synthetic screenshot frames its client area.
#[derive(Clone, Copy)]
struct Cut {
    left_border: bool,
    right_border: bool,
    extra_right: u32,
    top_border: bool,
    title_rows: u32,
    bottom_border: bool,
    cut_bottom: u32,
    cut_left: u32,
}

const WINDOWS: Cut = Cut {
    left_border: true,
    right_border: true,
    extra_right: 0,
    top_border: true,
    title_rows: 30,
    bottom_border: true,
    cut_bottom: 0,
    cut_left: 0,
};

/// A client image like a scene's: mostly black, with marks whose colour
/// says where they are, so any offset error shows up as a mismatch.
fn client(w: u32, h: u32) -> RgbaImage {
    RgbaImage::from_fn(w, h, |x, y| {
        if (x * 3 + y * 5) % 11 == 0 {
            Rgba([(x * 37 % 251) as u8, (y * 53 % 241) as u8, 200, 255])
        } else {
            BLACK
        }
    })
}

fn screenshot(c: &RgbaImage, f: Cut) -> RgbaImage {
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

fn detect(f: Cut) -> (ClientArea, RgbaImage, RgbaImage) {
    let c = client(64, 48);
    let shot = screenshot(&c, f);
    let area = find_client_area(&shot, 64, 48).unwrap();
    (area, area.crop_screenshot(&shot), area.crop_render(&c))
}

#[test]
fn standard_window_gives_the_exact_client() {
    let (area, got, want) = detect(WINDOWS);
    assert_eq!((area.x, area.y, area.width, area.height), (1, 31, 64, 48));
    assert!(area.is_complete(64, 48) && area.is_whole());
    assert!(
        matches!(
            area.frame,
            Frame::TitleBar {
                top: 1,
                rows: 30,
                ..
            }
        ),
        "{:?}",
        area.frame
    );
    assert_same(&got, &want, "crop");
}

#[test]
fn an_extra_black_column_on_the_right_is_ignored() {
    let (area, got, want) = detect(Cut {
        extra_right: 1,
        ..WINDOWS
    });
    assert_eq!((area.x, area.width), (1, 64));
    assert_same(&got, &want, "crop");
}

#[test]
fn a_missing_top_border_moves_the_client_up() {
    let (area, got, want) = detect(Cut {
        top_border: false,
        ..WINDOWS
    });
    assert_eq!(area.y, 30);
    assert_same(&got, &want, "crop");
}

#[test]
fn a_cut_bottom_leaves_a_shorter_visible_area() {
    for cut in [1, 3] {
        let (area, got, want) = detect(Cut {
            cut_bottom: cut,
            ..WINDOWS
        });
        assert_eq!(area.height, 48 + 1 - cut, "cut {cut}");
        assert_eq!((area.client_width, area.client_height), (64, 48));
        assert!(!area.is_complete(64, 48) || cut == 1);
        assert_same(&got, &want, &format!("cut {cut}"));
    }
}

#[test]
fn a_missing_left_border_starts_at_column_zero() {
    let (area, got, want) = detect(Cut {
        cut_left: 1,
        ..WINDOWS
    });
    assert_eq!((area.x, area.width, area.client_x), (0, 64, 0));
    assert_same(&got, &want, "crop");
}

#[test]
fn a_window_cut_on_the_left_maps_to_the_clients_right_part() {
    let (area, got, want) = detect(Cut {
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
    assert_eq!(area.frame, Frame::Bare);
    assert_same(&area.crop_screenshot(&c), &c, "whole");
}

#[test]
fn a_bare_image_of_another_size_is_the_client_whatever_the_hint() {
    let c = client(80, 80);
    let area = find_client_area(&c, 512, 512).unwrap();
    assert_eq!(area.frame, Frame::Bare);
    assert_eq!(
        (area.x, area.y, area.client_width, area.client_height),
        (0, 0, 80, 80)
    );
    // A plain black picture too: no frame is no error.
    let black = RgbaImage::from_pixel(70, 90, BLACK);
    let area = find_client_area(&black, 64, 48).unwrap();
    assert_eq!((area.client_width, area.client_height), (70, 90));
}

#[test]
fn a_bare_image_inside_one_pixel_borders_loses_them() {
    let c = client(60, 40);
    let mut framed = RgbaImage::from_pixel(62, 42, Rgba([0, 120, 215, 255]));
    image::imageops::replace(&mut framed, &c, 1, 1);
    let area = find_client_area(&framed, 512, 512).unwrap();
    assert_eq!((area.x, area.y, area.width, area.height), (1, 1, 60, 40));
    assert_same(&area.crop_screenshot(&framed), &c, "crop");
}

#[test]
fn the_pictures_size_wins_over_a_wrong_hint() {
    let shot = screenshot(&client(64, 48), WINDOWS);
    let area = find_client_area(&shot, 32, 32).unwrap();
    assert_eq!((area.client_width, area.client_height), (64, 48));
    assert_eq!((area.x, area.y), (1, 31));
    assert!(area.is_whole());
}

#[test]
fn every_window_style_gives_the_exact_client() {
    let styles = [
        ("windows light", WindowStyle::WINDOWS_LIGHT),
        ("windows dark", WindowStyle::WINDOWS_DARK),
        ("accent blue", WindowStyle::windows_accent([0, 120, 215])),
        ("accent red", WindowStyle::windows_accent([232, 17, 35])),
        ("accent green", WindowStyle::windows_accent([16, 124, 16])),
        ("accent grey", WindowStyle::windows_accent([118, 118, 118])),
        ("mac", WindowStyle::MAC),
        ("gnome dark", WindowStyle::GNOME_DARK),
        ("windows 7", WindowStyle::WINDOWS_7),
    ];
    for size in [(96, 96), (120, 90)] {
        let c = client(size.0, size.1);
        for (name, style) in styles {
            let shot = wrap(&c, &style);
            // The hint is wrong on purpose: the picture must decide.
            let area = find_client_area(&shot, 512, 512).unwrap_or_else(|e| panic!("{name}: {e}"));
            let (ox, oy) = client_offset(&style);
            assert_eq!(
                (area.x, area.y, area.width, area.height),
                (ox, oy, size.0, size.1),
                "{name} {size:?}: {area:?}"
            );
            assert!(
                matches!(area.frame, Frame::TitleBar { .. }),
                "{name}: {:?}",
                area.frame
            );
            assert_same(&area.crop_screenshot(&shot), &c, name);
        }
    }
}

#[test]
fn frames_are_described_by_their_shade() {
    let f = |c| Frame::TitleBar {
        top: 1,
        rows: 30,
        colour: c,
    };
    assert!(f([255, 255, 255]).describe().starts_with("light"));
    assert!(f([32, 32, 32]).describe().starts_with("dark"));
    assert!(f([0, 120, 215]).describe().starts_with("coloured"));
    assert_eq!(Frame::Bare.describe(), "no window frame");
}

#[test]
fn jpeg_screenshots_are_read_as_well() {
    // A wireframe-like client: black, with a few white lines.
    let c = RgbaImage::from_fn(96, 96, |x, y| {
        if x == 20 || y == 60 || x == y {
            Rgba([255, 255, 255, 255])
        } else {
            BLACK
        }
    });
    for (name, style) in [
        ("light", WindowStyle::WINDOWS_LIGHT),
        ("dark", WindowStyle::WINDOWS_DARK),
        ("accent", WindowStyle::windows_accent([0, 120, 215])),
        ("mac", WindowStyle::MAC),
    ] {
        let shot = wrap(&c, &style);
        let mut bytes = Vec::new();
        let rgb = image::DynamicImage::ImageRgba8(shot).to_rgb8();
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 90)
            .encode_image(&rgb)
            .unwrap();
        let back = image::load_from_memory(&bytes).unwrap().to_rgba8();
        let area = find_client_area(&back, 512, 512).unwrap();
        let (ox, oy) = client_offset(&style);
        eprintln!("{name}: {area:?}");
        assert_eq!(
            (area.x, area.y, area.width, area.height),
            (ox, oy, 96, 96),
            "{name}: {area:?}"
        );
    }
}
