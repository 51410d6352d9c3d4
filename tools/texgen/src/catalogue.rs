//! Every texture the demo scenes use: its file name, its size, and the
//! function that paints it. Keeping them in one table makes the list the
//! regeneration command walks the same as the list the README shows.

use crate::canvas::{Canvas, rgb};
use crate::stellar::Face;
use crate::{gas, rings, rocky, stellar, uvgrid, worlds};

/// One output file.
pub struct Texture {
    pub file: &'static str,
    pub what: &'static str,
    pub paint: fn() -> Canvas,
}

macro_rules! tex {
    ($file:expr, $what:expr, $paint:expr) => {
        Texture {
            file: $file,
            what: $what,
            paint: $paint,
        }
    };
}

fn face(f: Face) -> Canvas {
    stellar::star_field_face(f, 512)
}

/// The 2021 project's kind of sky face: 4096×256, for the benchmark scene.
fn wide(f: Face) -> Canvas {
    stellar::star_field_face_sized(f, 4096, 256)
}

/// The full list, in the order they are written.
pub fn all() -> Vec<Texture> {
    vec![
        tex!("sun.jpg", "granulated photosphere", || stellar::sun(
            1024, 512
        )),
        tex!("mercury.jpg", "cratered grey-brown", || rocky::mercury()
            .render(512, 256)),
        tex!("venus.jpg", "cloud deck", || worlds::venus(512, 256)),
        tex!("earth.jpg", "oceans, continents, ice, clouds", || {
            worlds::earth(1024, 512)
        }),
        tex!("moon.jpg", "maria and craters", || rocky::moon()
            .render(512, 256)),
        tex!("mars.jpg", "rust, craters, polar caps", || rocky::mars()
            .render(512, 256)),
        tex!("phobos.jpg", "dark cratered moonlet", || {
            rocky::small_body(402, rgb(62, 56, 50), rgb(120, 110, 98)).render(256, 128)
        }),
        tex!("deimos.jpg", "dark cratered moonlet", || {
            rocky::small_body(403, rgb(80, 72, 62), rgb(140, 128, 112)).render(256, 128)
        }),
        tex!("jupiter.jpg", "belts, zones, Great Red Spot", || {
            gas::jupiter().render(1024, 512)
        }),
        tex!("io.jpg", "sulphur and volcanoes", || worlds::io(256, 128)),
        tex!("europa.jpg", "ice with lineae", || worlds::europa(256, 128)),
        tex!("ganymede.jpg", "grooved ice, craters", || rocky::ganymede()
            .render(256, 128)),
        tex!("callisto.jpg", "saturated craters", || rocky::callisto()
            .render(256, 128)),
        tex!("saturn.jpg", "muted bands", || gas::saturn()
            .render(512, 256)),
        tex!("titan.jpg", "orange haze", || worlds::titan(256, 128)),
        tex!(
            "saturn-rings.png",
            "ring density as alpha (radius along u)",
            || { rings::saturn_rings(1024, 16, true) }
        ),
        tex!(
            "saturn-rings.jpg",
            "ring bands on black (radius along u)",
            || { rings::saturn_rings(1024, 16, false) }
        ),
        tex!("uranus.jpg", "pale cyan", || gas::uranus().render(512, 256)),
        tex!("neptune.jpg", "blue bands, dark spot", || gas::neptune()
            .render(512, 256)),
        tex!("asteroid.jpg", "battered rock", || {
            rocky::small_body(1101, rgb(70, 64, 58), rgb(150, 138, 120)).render(256, 128)
        }),
        tex!("comet.jpg", "dusty crust, icy patches (tiles)", || {
            rings::comet(256)
        }),
        tex!("stars.jpg", "star field, equirectangular", || {
            stellar::star_field_equirect(2048, 1024)
        }),
        tex!("stars-top.jpg", "star field cube face", || face(Face::Top)),
        tex!("stars-bottom.jpg", "star field cube face", || face(
            Face::Bottom
        )),
        tex!("stars-left.jpg", "star field cube face", || face(
            Face::Left
        )),
        tex!("stars-right.jpg", "star field cube face", || face(
            Face::Right
        )),
        tex!("stars-front.jpg", "star field cube face", || face(
            Face::Front
        )),
        tex!("stars-back.jpg", "star field cube face", || face(
            Face::Back
        )),
        tex!("bench-sky-top.jpg", "benchmark sky face, 4096×256", || {
            wide(Face::Top)
        }),
        tex!(
            "bench-sky-bottom.jpg",
            "benchmark sky face, 4096×256",
            || wide(Face::Bottom)
        ),
        tex!(
            "bench-sky-left.jpg",
            "benchmark sky face, 4096×256",
            || wide(Face::Left)
        ),
        tex!(
            "bench-sky-right.jpg",
            "benchmark sky face, 4096×256",
            || wide(Face::Right)
        ),
        tex!(
            "bench-sky-front.jpg",
            "benchmark sky face, 4096×256",
            || wide(Face::Front)
        ),
        tex!(
            "bench-sky-back.jpg",
            "benchmark sky face, 4096×256",
            || wide(Face::Back)
        ),
        tex!("uv-grid.jpg", "UV test grid, A1 top left", || {
            uvgrid::uv_grid(512)
        }),
    ]
}

#[cfg(test)]
mod tests {
    #[test]
    fn file_names_are_unique() {
        let mut names: Vec<_> = super::all().iter().map(|t| t.file).collect();
        let n = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), n);
    }
}
