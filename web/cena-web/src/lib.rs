//! cena in the browser (issue 19): the page's canvas drawn by the same
//! `cena-render` code as `cena render` and `cena view`, on WebGPU where the
//! browser has it and WebGL2 otherwise.
//!
//! What it does, in order:
//! 1. reads the query ([`query::Query`]: `?scene=URL`, `?time=SECONDS`,
//!    `?paused`, `?backend=webgpu|webgl2`; the solar-system demo by default);
//! 2. starts wgpu on the canvas ([`gpu::start`]) and says which backend it
//!    chose;
//! 3. loads the scene ([`load::load`]): over HTTP the scene, its includes
//!    and every file it names, into a [`cena_source::Memory`]; the renderer
//!    reads its models and textures from the same memory;
//! 4. runs cena-view's viewer on the canvas ([`view`]): the same panel,
//!    keys, mouse, cameras, picking and help as `cena view`.
//!
//! Files dropped on the page or picked with its inputs come in through
//! [`open_files`] (the page's script walks folders), and replace the scene;
//! a scene that fails to load leaves the last one drawn and its error, with
//! `file:line:col` and the source line, in `#messages`.
//!
//! The page learns what happened through `document.body.dataset`: `backend`
//! (`webgpu` or `webgl2`), `adapter`, `frames` (frames drawn so far),
//! `firstFrameMs` (`performance.now()` when the first frame was presented),
//! `scene` (the path of the scene drawn), `sceneFrames` (frames drawn of
//! it), `loads` (scenes loaded so far), and `error`; on the way, `fetched`
//! (the query's scene file arrived), `loaded` (a scene was loaded and
//! handed to the viewer) and `received` (the viewer got it), so a test
//! that waits in vain can say where the page stopped.

#![cfg(target_arch = "wasm32")]

mod dropped;
mod generate;
mod gpu;
mod load;
mod page;
mod query;
mod view;

use std::cell::RefCell;
use std::path::PathBuf;

use cena_source::Memory;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use load::Origin;
use page::{clear_messages, document, show_error};

thread_local! {
    /// The last drop, so another of its scenes can be chosen.
    static DROP: RefCell<Option<Memory>> = const { RefCell::new(None) };
}

/// The module's entry point: installs the panic hook and starts the page.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| show_error(&format!("panic: {info}"))));
    wasm_bindgen_futures::spawn_local(async {
        if let Err(e) = run().await {
            show_error(&e);
        }
    });
}

async fn run() -> Result<(), String> {
    let query = query::Query::read()?;
    let canvas: web_sys::HtmlCanvasElement = document()
        .get_element_by_id("cena")
        .ok_or("the page has no <canvas id=\"cena\">")?
        .dyn_into()
        .map_err(|_| "#cena is not a canvas")?;
    let scene_url = query.scene.clone();
    // The GPU starts while the scene is fetched.
    view::run(query, canvas)?;
    let (prefix, path) = load::split_url(&scene_url);
    let mut files = Memory::new();
    files.insert(&path, load::fetch_required(&prefix, &path).await?);
    page::set_data("fetched", &path.display().to_string());
    open(files, path, Origin::Http(prefix)).await;
    Ok(())
}

/// Loads the scene at `path` from `files` (completing them from `origin`)
/// and hands it to the viewer; on failure the page keeps the last scene
/// and shows the error.
async fn open(files: Memory, path: PathBuf, origin: Origin) {
    clear_messages();
    match load::load(files, &path, &origin).await {
        Ok(loaded) => {
            page::set_data("loaded", &path.display().to_string());
            view::send(view::UserEvent::Loaded(Box::new(loaded)));
        }
        Err(e) => show_error(&e),
    }
}

/// Files dropped on the page or picked with one of its inputs: `paths`
/// relative to what was dropped (`folder/sub/file`), `data` their bytes in
/// the same order. Draws the first scene among them and returns every
/// scene's path, for the page's list.
#[wasm_bindgen]
pub async fn open_files(paths: Vec<String>, data: Vec<js_sys::Uint8Array>) -> Vec<String> {
    let bytes: Vec<Vec<u8>> = data.iter().map(|d| d.to_vec()).collect();
    let files = dropped::memory(&paths, bytes);
    let scenes = dropped::scenes(&files);
    DROP.with(|d| *d.borrow_mut() = Some(files.clone()));
    match scenes.first() {
        Some(first) => open(files, first.clone(), Origin::Dropped).await,
        None => {
            clear_messages();
            show_error(&format!(
                "none of the {} files dropped is a scene (an .xml file whose root is <world> or \
                 <scene>)",
                paths.len()
            ));
        }
    }
    scenes.iter().map(|p| p.display().to_string()).collect()
}

/// Draws another scene of the last drop (one of the paths [`open_files`]
/// returned).
#[wasm_bindgen]
pub async fn open_scene(path: String) {
    let Some(files) = DROP.with(|d| d.borrow().clone()) else {
        show_error("no files were dropped");
        return;
    };
    open(files, PathBuf::from(path), Origin::Dropped).await;
}
