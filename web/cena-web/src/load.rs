//! Gathering a scene's files into one [`Memory`] and loading it from
//! there, with the loader's own path rules (`\`, case) and messages.
//!
//! Over HTTP the files come in rounds: the scene, then each include the
//! loader asks for (it stops at the first one missing, so a chain of
//! includes takes a round each), then every model and texture at once.
//! From a drop the files are all there already. Either way a model that is
//! still missing is made by cena's generator from the command in the
//! scene's comments ([`crate::generate`]), and the scene is then loaded
//! with every check, as `cena view` loads it from disk.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use cena_scene::{LoadOptions, Scene, SceneError};
use cena_source::{Memory, Source};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;

use crate::page::{js, show_message};

/// Where missing files may come from.
pub enum Origin {
    /// Fetched relative to this prefix (`""`: the page's own origin and
    /// folder; `"https://host"` for a scene on another host, whose paths
    /// are then absolute).
    Http(String),
    /// Only what was dropped or picked.
    Dropped,
}

/// More include rounds than any real scene needs; a bound, so a server
/// that answers every name cannot keep the page fetching for ever.
const MAX_ROUNDS: usize = 256;

/// A loaded scene and the files it was loaded from (the renderer reads
/// its models and textures from the same source).
pub struct Loaded {
    /// The scene, loaded with every check.
    pub scene: Scene,
    /// Every file: fetched, dropped or generated.
    pub files: Arc<dyn Source>,
}

/// Why a load failed: the message with `file:line:col` and the source
/// line under it, ready for the page.
pub type LoadError = String;

/// Completes `files` for the scene at `path` and loads it.
pub async fn load(mut files: Memory, path: &Path, origin: &Origin) -> Result<Loaded, LoadError> {
    let mut tried: Vec<PathBuf> = Vec::new();
    for _ in 0..MAX_ROUNDS {
        let probe = cena_scene::load_from(
            Arc::new(files.clone()),
            path,
            &LoadOptions { check_files: false },
        );
        match probe {
            Err(SceneError::MissingFile {
                what,
                path: missing,
                ..
            }) if what == "included scene" && !tried.contains(&missing) => {
                tried.push(missing.clone());
                if let Origin::Http(prefix) = origin
                    && let Some(bytes) = fetch_optional(prefix, &missing).await?
                {
                    files.insert(&missing, bytes);
                    continue;
                }
                break;
            }
            Err(_) => break,
            Ok(probe) => {
                if let Origin::Http(prefix) = origin {
                    fetch_named(&mut files, &probe, prefix).await;
                }
                crate::generate::missing_models(&mut files, &probe);
                break;
            }
        }
    }
    let files: Arc<dyn Source> = Arc::new(files);
    match cena_scene::load_from(files.clone(), path, &LoadOptions::default()) {
        Ok(scene) => Ok(Loaded { scene, files }),
        Err(e) => Err(e.render_from(&*files)),
    }
}

/// Fetches every model and texture the scene names that `files` lacks,
/// all requests in flight at once. A missing file stays missing: the
/// checked load reports it as it would on disk.
async fn fetch_named(files: &mut Memory, probe: &Scene, prefix: &str) {
    let mut names: Vec<PathBuf> = probe
        .meshes
        .iter()
        .chain(&probe.textures)
        .map(|f| f.path.clone())
        .filter(|p| files.get(p).is_none())
        .collect();
    names.sort();
    names.dedup();
    let pending: Vec<(PathBuf, js_sys::Promise)> = names
        .into_iter()
        .filter_map(|p| {
            let url = url_of(prefix, &p)?;
            Some((p, fetch_body(&url)))
        })
        .collect();
    for (p, promise) in pending {
        match body_bytes(promise).await {
            Ok(Some(bytes)) => files.insert(&p, bytes),
            Ok(None) => {}
            Err(e) => show_message(&format!("{}: {e}", p.display())),
        }
    }
}

/// Splits a scene URL into the prefix its files are fetched under and the
/// path the loader sees: `https://host/a/s.xml` is `https://host` and
/// `/a/s.xml`; a URL without a scheme is relative to the page (prefix
/// `""`). A query or fragment is dropped.
pub fn split_url(url: &str) -> (String, PathBuf) {
    let url = url.split(['?', '#']).next().unwrap_or(url);
    if let Some(scheme_end) = url.find("://") {
        let rest = &url[scheme_end + 3..];
        let host_end = rest.find('/').map_or(url.len(), |i| scheme_end + 3 + i);
        let path = &url[host_end..];
        (
            url[..host_end].to_string(),
            PathBuf::from(if path.is_empty() { "/" } else { path }),
        )
    } else {
        (String::new(), PathBuf::from(url))
    }
}

/// The URL of a path the loader built, `/`-separated.
fn url_of(prefix: &str, path: &Path) -> Option<String> {
    let s = path.to_str()?.replace('\\', "/");
    Some(format!("{prefix}{s}"))
}

/// The scene file itself: its absence is an error, not a warning.
pub async fn fetch_required(prefix: &str, path: &Path) -> Result<Vec<u8>, LoadError> {
    fetch_optional(prefix, path)
        .await?
        .ok_or_else(|| format!("{}: not found (HTTP)", path.display()))
}

async fn fetch_optional(prefix: &str, path: &Path) -> Result<Option<Vec<u8>>, LoadError> {
    let Some(url) = url_of(prefix, path) else {
        return Ok(None);
    };
    body_bytes(fetch_body(&url)).await
}

#[wasm_bindgen(inline_js = "export function fetch_body(url) { \
    const once = (ms) => { \
        const stop = new AbortController(); \
        const timer = setTimeout(() => stop.abort(), ms); \
        return fetch(url, { signal: stop.signal }) \
            .then((r) => (r.ok ? r.arrayBuffer() : null)) \
            .finally(() => clearTimeout(timer)); \
    }; \
    return once(15000).catch(() => once(60000)); }")]
extern "C" {
    /// `fetch(url)` with its body read as soon as it arrives: a promise of
    /// an `ArrayBuffer`, or `null` on an HTTP error status. A request that
    /// has not finished after 15 s is dropped and asked again once (60 s):
    /// in headless chromium against `cena web`, one or two requests of a
    /// burst (a scene's textures, all at once) now and then never
    /// finished, though the server had sent every byte, and the page never
    /// drew.
    fn fetch_body(url: &str) -> js_sys::Promise;
}

/// What [`fetch_body`] promised: the bytes, or `None` for a missing file.
async fn body_bytes(promise: js_sys::Promise) -> Result<Option<Vec<u8>>, LoadError> {
    let body = JsFuture::from(promise).await.map_err(js)?;
    if body.is_null() {
        return Ok(None);
    }
    Ok(Some(js_sys::Uint8Array::new(&body).to_vec()))
}
