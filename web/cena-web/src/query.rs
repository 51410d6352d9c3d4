//! What the page's query asks for: `?scene=URL`, `?time=SECONDS`,
//! `?paused`, `?backend=webgpu|webgl2|auto`.

use crate::page::{js, window};

/// The scene drawn when the query names none: the demo, copied into
/// `web/dist/scenes/` by `scripts/build-web.sh`.
pub const DEMO: &str = "scenes/solar-system.xml";

/// The query, read once when the page starts.
pub struct Query {
    /// The scene's URL, relative to the page or absolute.
    pub scene: String,
    /// Scene time at the first frame, in seconds.
    pub time: f32,
    /// Whether the clock starts stopped (`?paused`), for tests and stills.
    pub paused: bool,
    /// Which wgpu backends may be chosen.
    pub backends: wgpu::Backends,
}

impl Query {
    /// Reads `location.search`; a bad value is an error the page shows.
    pub fn read() -> Result<Self, String> {
        let search = window().location().search().map_err(js)?;
        let params = web_sys::UrlSearchParams::new_with_str(&search).map_err(js)?;
        let time = match params.get("time") {
            Some(t) => t
                .parse()
                .map_err(|_| format!("?time={t}: expected a number of seconds"))?,
            None => 0.0,
        };
        let backends = match params.get("backend").as_deref() {
            None | Some("") | Some("auto") => wgpu::Backends::BROWSER_WEBGPU | wgpu::Backends::GL,
            Some("webgpu") => wgpu::Backends::BROWSER_WEBGPU,
            Some("webgl2") | Some("webgl") => wgpu::Backends::GL,
            Some(other) => {
                return Err(format!("?backend={other}: expected webgpu, webgl2 or auto"));
            }
        };
        Ok(Query {
            scene: params.get("scene").unwrap_or_else(|| DEMO.to_string()),
            time,
            paused: params.has("paused"),
            backends,
        })
    }
}
