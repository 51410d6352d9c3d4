//! Image comparison for cena, with no GPU in sight so every rule can be
//! unit-tested anywhere.
//!
//! The course's reference images are window screenshots (of any system,
//! any title-bar colour, any size), so the first job is
//! [`find_client_area`]: cut the rendered area out of the window frame,
//! read from the picture, not from per-file offsets; [`detect_axes`] then
//! says whether the reference shows the coordinate axes. After that, two kinds of metric
//! cover the two kinds of reference:
//!
//! - wireframes (phases 1–3) are thin lines, where a one-pixel shift between
//!   rasterisers must not count as a miss: [`line_score`] matches line pixels
//!   within a tolerance and reports precision, recall and F-score;
//! - lit scenes (phase 4) are filled surfaces: [`surface_score`] gives the
//!   IoU of the non-black masks and the mean colour error where both cover.
//!
//! [`compare`] and [`check_match`] serve ordinary image tests ("does this
//! render match that one within tolerance?"), and [`diff`] and [`sheet`] make
//! the pictures a person needs to see *why* a comparison failed.

pub mod axes;
pub mod check;
pub mod client_area;
pub mod diff;
mod error;
mod font;
pub mod io;
pub mod mask;
pub mod metrics;
pub mod sheet;
pub mod synthetic;

pub use axes::{Axes, detect_axes};
pub use check::{Tolerance, check_match};
pub use client_area::{ClientArea, Frame, crop_client, find_client_area};
pub use error::CompareError;
pub use image::{Rgba, RgbaImage};
pub use io::{load_rgba, save_png, write_bytes_atomic};
pub use mask::Mask;
pub use metrics::{
    LINE_THRESHOLD, LineScore, NON_BLACK_THRESHOLD, Stats, SurfaceScore, compare,
    compare_with_slack, line_score, line_score_images, mask_iou, mean_rgb_error, surface_score,
};
