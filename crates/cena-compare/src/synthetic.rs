//! Synthetic window frames around a client image, for tests: the frames
//! course kits' screenshots come in (Windows 10 light, dark and accent
//! title bars with their one-pixel border, a grey gradient with a line
//! under it, a dark header bar with rounded corners), so client-area
//! detection can be tested on every class without committing screenshots.

use image::{Rgba, RgbaImage};

/// How a title bar is filled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TitleFill {
    /// One RGB colour over the whole bar.
    Solid([u8; 3]),
    /// A vertical gradient from the top row's colour to the bottom row's.
    Gradient([u8; 3], [u8; 3]),
}

/// One window style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WindowStyle {
    /// Title bar rows (0: no title bar).
    pub title_rows: u32,
    /// The title bar's background.
    pub title: TitleFill,
    /// The title text's and buttons' colour.
    pub text: [u8; 3],
    /// A border around the whole window ...
    pub border: Option<[u8; 3]>,
    /// ... this many pixels wide (1 for Windows 10's).
    pub border_width: u32,
    /// A one-pixel line between the title bar and the client.
    pub separator: Option<[u8; 3]>,
    /// Radius of the title bar's rounded top corners (0: square).
    pub corner_radius: u32,
    /// What shows outside rounded corners (the desktop).
    pub outside: [u8; 3],
}

impl WindowStyle {
    /// Windows 10, light: white title bar, grey one-pixel border (the
    /// course's own screenshots).
    pub const WINDOWS_LIGHT: Self = Self {
        title_rows: 30,
        title: TitleFill::Solid([255, 255, 255]),
        text: [0, 0, 0],
        border: Some([112, 112, 112]),
        border_width: 1,
        separator: None,
        corner_radius: 0,
        outside: [255, 255, 255],
    };
    /// Windows 10, dark mode: a (32, 32, 32) title bar, barely lighter
    /// than a black scene.
    pub const WINDOWS_DARK: Self = Self {
        title_rows: 30,
        title: TitleFill::Solid([32, 32, 32]),
        text: [255, 255, 255],
        border: Some([60, 60, 60]),
        border_width: 1,
        separator: None,
        corner_radius: 0,
        outside: [255, 255, 255],
    };

    /// Windows 10 with "accent colour on title bars": the title bar and
    /// the border in the accent colour.
    pub const fn windows_accent(accent: [u8; 3]) -> Self {
        Self {
            title_rows: 30,
            title: TitleFill::Solid(accent),
            text: [255, 255, 255],
            border: Some(accent),
            border_width: 1,
            separator: None,
            corner_radius: 0,
            outside: [255, 255, 255],
        }
    }

    /// A macOS-like frame: a light grey gradient 28 rows high, a darker
    /// line under it, no side borders.
    pub const MAC: Self = Self {
        title_rows: 28,
        title: TitleFill::Gradient([236, 236, 236], [211, 211, 211]),
        text: [77, 77, 77],
        border: None,
        border_width: 0,
        separator: Some([176, 176, 176]),
        corner_radius: 5,
        outside: [255, 255, 255],
    };

    /// A Windows 7-like basic frame: a light blue gradient title bar and
    /// a 4-pixel border of the same blue.
    pub const WINDOWS_7: Self = Self {
        title_rows: 26,
        title: TitleFill::Gradient([185, 209, 234], [205, 222, 240]),
        text: [0, 0, 0],
        border: Some([185, 209, 234]),
        border_width: 4,
        separator: None,
        corner_radius: 0,
        outside: [255, 255, 255],
    };

    /// A GNOME-like dark header bar, 37 rows, rounded top corners.
    pub const GNOME_DARK: Self = Self {
        title_rows: 37,
        title: TitleFill::Solid([48, 48, 48]),
        text: [238, 238, 236],
        border: None,
        border_width: 0,
        separator: None,
        corner_radius: 8,
        outside: [200, 200, 200],
    };
}

fn px(c: [u8; 3]) -> Rgba<u8> {
    Rgba([c[0], c[1], c[2], 255])
}

fn title_colour(fill: TitleFill, row: u32, rows: u32) -> [u8; 3] {
    match fill {
        TitleFill::Solid(c) => c,
        TitleFill::Gradient(a, b) => {
            let t = f64::from(row) / f64::from(rows.saturating_sub(1).max(1));
            let mix = |k: usize| {
                (f64::from(a[k]) + (f64::from(b[k]) - f64::from(a[k])) * t).round() as u8
            };
            [mix(0), mix(1), mix(2)]
        }
    }
}

/// The client image inside a window of this style. The client's top-left
/// pixel lands at ([`client_offset`]).
pub fn wrap(client: &RgbaImage, style: &WindowStyle) -> RgbaImage {
    let (cw, ch) = client.dimensions();
    let b = border_width(style);
    let sep = u32::from(style.separator.is_some());
    let (ox, oy) = client_offset(style);
    let w = cw + 2 * b;
    let h = oy + ch + b;
    let mut img = RgbaImage::from_pixel(w, h, px(style.outside));
    for y in 0..h {
        for x in 0..w {
            let border = style
                .border
                .filter(|_| x < b || y < b || x >= w - b || y >= h - b);
            let p = if let Some(c) = border {
                c
            } else if y < b + style.title_rows {
                let row = y - b;
                let xi = x - b;
                if outside_corner(xi, row, cw, style.corner_radius) {
                    style.outside
                } else if title_ink(xi, row, cw, style.title_rows) {
                    style.text
                } else {
                    title_colour(style.title, row, style.title_rows)
                }
            } else if sep == 1 && y == b + style.title_rows {
                style.separator.unwrap_or(style.outside)
            } else {
                let p = client.get_pixel(x - ox, y - oy).0;
                [p[0], p[1], p[2]]
            };
            img.put_pixel(x, y, px(p));
        }
    }
    img
}

fn border_width(style: &WindowStyle) -> u32 {
    if style.border.is_some() {
        style.border_width.max(1)
    } else {
        0
    }
}

/// Where the client area starts in a window of this style.
pub fn client_offset(style: &WindowStyle) -> (u32, u32) {
    let b = border_width(style);
    let sep = u32::from(style.separator.is_some());
    (b, b + style.title_rows + sep)
}

/// Whether a title-bar pixel is outside a rounded top corner.
fn outside_corner(x: u32, y: u32, width: u32, radius: u32) -> bool {
    if radius == 0 || y >= radius {
        return false;
    }
    let r = f64::from(radius);
    let dy = r - f64::from(y) - 0.5;
    let dx = if x < radius {
        r - f64::from(x) - 0.5
    } else if x + radius >= width {
        f64::from(x + radius + 1 - width) - 0.5
    } else {
        return false;
    };
    dx * dx + dy * dy > r * r
}

/// The title text (a dotted band a third of the width) and three buttons
/// at the right, as a title bar's dark or light marks.
fn title_ink(x: u32, y: u32, width: u32, rows: u32) -> bool {
    let mid = rows / 2;
    let text =
        (30..30 + width / 3).contains(&x) && y.abs_diff(mid) <= 4 && (x + y).is_multiple_of(3);
    let button = (0..3).any(|i| {
        let centre = width.saturating_sub(23 + 46 * i);
        x.abs_diff(centre) <= 5 && y == mid
    });
    text || button
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_client_sits_at_the_offset() {
        let client = RgbaImage::from_fn(20, 10, |x, y| Rgba([x as u8, y as u8, 7, 255]));
        for style in [
            WindowStyle::WINDOWS_LIGHT,
            WindowStyle::MAC,
            WindowStyle::GNOME_DARK,
            WindowStyle::windows_accent([0, 120, 215]),
        ] {
            let img = wrap(&client, &style);
            let (ox, oy) = client_offset(&style);
            assert_eq!(img.get_pixel(ox, oy).0, [0, 0, 7, 255], "{style:?}");
            assert_eq!(img.get_pixel(ox + 19, oy + 9).0, [19, 9, 7, 255]);
        }
    }
}
