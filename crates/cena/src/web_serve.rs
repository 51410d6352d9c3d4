//! What `cena web` answers: the browser build's files at `/`, a scene
//! folder's files under `/scene/`, and `/scene/__list`, a JSON list of that
//! folder's files (so the page can fix a name's case or `\` as the disk
//! loader does; a static host has no listing). Nothing outside the two
//! folders is reachable: `..`, absolute paths and links that lead out are
//! refused.

use std::path::{Component, Path, PathBuf};

use anyhow::Context;

/// The most files `/scene/__list` reports: a scene folder is small; a home
/// folder passed by mistake should not stall the server.
const MAX_LISTED: usize = 100_000;

/// The two folders served, resolved once.
#[derive(Debug, Clone)]
pub struct Routes {
    dist: PathBuf,
    scene: Option<PathBuf>,
}

/// The answer to one request, before it is sent.
#[derive(Debug, PartialEq, Eq)]
pub enum Reply {
    /// A file to send, with its content type.
    File(PathBuf, &'static str),
    /// The scene folder's file list, as JSON.
    List(String),
    /// Nothing there (or nothing that may be served).
    NotFound,
    /// A method other than GET or HEAD.
    BadMethod,
}

impl Routes {
    /// Routes for the browser build `dist` and an optional scene folder.
    pub fn new(dist: &Path, scene: Option<&Path>) -> anyhow::Result<Routes> {
        let dist = dist
            .canonicalize()
            .with_context(|| format!("cannot open {}", dist.display()))?;
        let scene = scene
            .map(|s| {
                s.canonicalize()
                    .with_context(|| format!("cannot open {}", s.display()))
            })
            .transpose()?;
        Ok(Routes { dist, scene })
    }

    /// What to answer to `method url`.
    pub fn reply(&self, method: &str, url: &str) -> Reply {
        if method != "GET" && method != "HEAD" {
            return Reply::BadMethod;
        }
        let path = url.split(['?', '#']).next().unwrap_or("");
        let Ok(path) = urlencoding::decode(path) else {
            return Reply::NotFound;
        };
        let rel = path.trim_start_matches('/');
        if let Some(rest) =
            rel.strip_prefix("scene/")
                .or(if rel == "scene" { Some("") } else { None })
        {
            let Some(root) = &self.scene else {
                return Reply::NotFound;
            };
            if rest == "__list" {
                return Reply::List(list_json(root));
            }
            return file_under(root, rest);
        }
        let rel = if rel.is_empty() { "index.html" } else { rel };
        file_under(&self.dist, rel)
    }
}

/// `rel` inside `root`, if it is a plain relative path to a file that is
/// still inside `root` once links are followed.
fn file_under(root: &Path, rel: &str) -> Reply {
    let rel = Path::new(rel);
    if rel.as_os_str().is_empty()
        || rel.to_string_lossy().contains('\0')
        || !rel.components().all(|c| matches!(c, Component::Normal(_)))
    {
        return Reply::NotFound;
    }
    match root.join(rel).canonicalize() {
        Ok(full) if full.starts_with(root) && full.is_file() => {
            let kind = content_type(&full);
            Reply::File(full, kind)
        }
        _ => Reply::NotFound,
    }
}

/// The content type a browser needs; `.wasm` must be `application/wasm`
/// for streaming compilation.
pub fn content_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "wasm" => "application/wasm",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "xml" => "application/xml",
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "glb" => "model/gltf-binary",
        "gltf" => "model/gltf+json",
        "3d" | "obj" | "mtl" | "ply" | "patch" | "txt" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// Every file under `root` as a JSON array of `/`-separated relative paths,
/// in sorted order (at most [`MAX_LISTED`]).
fn list_json(root: &Path) -> String {
    let mut files = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let Ok(kind) = e.file_type() else { continue };
            let path = e.path();
            if kind.is_dir() {
                stack.push(path);
            } else if kind.is_file()
                && files.len() < MAX_LISTED
                && let Ok(rel) = path.strip_prefix(root)
            {
                let parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                files.push(parts.join("/"));
            }
        }
    }
    files.sort();
    serde_json::to_string(&files).unwrap_or_else(|_| "[]".into())
}

/// Answers requests until the process is stopped. A request that cannot be
/// answered (the client went away) is logged and skipped.
pub fn serve(server: &tiny_http::Server, routes: &Routes) {
    // A reply each on its own thread: a large file to a slow reader (the
    // page's 7 MB module) must not hold back the scene's small files,
    // which the browser test saw stall a page now and then.
    std::thread::scope(|s| {
        for rq in server.incoming_requests() {
            s.spawn(move || answer(rq, routes));
        }
    });
}

fn answer(rq: tiny_http::Request, routes: &Routes) {
    let reply = routes.reply(rq.method().as_str(), rq.url());
    let result = match reply {
        Reply::File(path, kind) => match std::fs::File::open(&path) {
            Ok(f) => rq.respond(with_headers(tiny_http::Response::from_file(f), kind)),
            Err(_) => rq.respond(text(404, "not found")),
        },
        Reply::List(json) => rq.respond(with_headers(
            tiny_http::Response::from_string(json),
            "application/json",
        )),
        Reply::NotFound => rq.respond(text(404, "not found")),
        Reply::BadMethod => rq.respond(text(405, "only GET and HEAD")),
    };
    if let Err(e) = result {
        tracing::warn!("cena web: a reply was not sent: {e}");
    }
}

fn with_headers<R: std::io::Read>(r: tiny_http::Response<R>, kind: &str) -> tiny_http::Response<R> {
    let header = |k: &str, v: &str| {
        tiny_http::Header::from_bytes(k.as_bytes(), v.as_bytes())
            .expect("the header names and values here are ASCII")
    };
    r.with_header(header("Content-Type", kind))
        .with_header(header("Cache-Control", "no-store"))
}

fn text(code: u16, body: &str) -> tiny_http::Response<std::io::Cursor<Vec<u8>>> {
    with_headers(
        tiny_http::Response::from_string(body).with_status_code(code),
        "text/plain; charset=utf-8",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn routes() -> (tempfile::TempDir, Routes) {
        let t = tempfile::tempdir().unwrap();
        let dist = t.path().join("dist");
        let scene = t.path().join("scene");
        std::fs::create_dir_all(dist.join("pkg")).unwrap();
        std::fs::create_dir_all(scene.join("models")).unwrap();
        std::fs::write(dist.join("index.html"), "<html>").unwrap();
        std::fs::write(dist.join("pkg/cena_web_bg.wasm"), b"\0asm").unwrap();
        std::fs::write(scene.join("s.xml"), "<world/>").unwrap();
        std::fs::write(scene.join("models/Box 1.3d"), "0\n0\n").unwrap();
        std::fs::write(t.path().join("secret.txt"), "no").unwrap();
        let r = Routes::new(&dist, Some(&scene)).unwrap();
        (t, r)
    }

    fn kind(r: &Reply) -> Option<&'static str> {
        match r {
            Reply::File(_, k) => Some(k),
            _ => None,
        }
    }

    #[test]
    fn the_page_and_its_wasm_come_with_their_types() {
        let (_t, r) = routes();
        assert_eq!(kind(&r.reply("GET", "/")), Some("text/html; charset=utf-8"));
        assert_eq!(
            kind(&r.reply("GET", "/?time=30&paused")),
            Some("text/html; charset=utf-8")
        );
        assert_eq!(
            kind(&r.reply("HEAD", "/pkg/cena_web_bg.wasm")),
            Some("application/wasm")
        );
        assert_eq!(r.reply("POST", "/"), Reply::BadMethod);
    }

    #[test]
    fn scene_files_are_under_scene_with_escapes_decoded() {
        let (_t, r) = routes();
        assert_eq!(
            kind(&r.reply("GET", "/scene/s.xml")),
            Some("application/xml")
        );
        assert!(matches!(
            r.reply("GET", "/scene/models/Box%201.3d"),
            Reply::File(..)
        ));
        assert_eq!(r.reply("GET", "/scene/models/box 1.3d"), Reply::NotFound);
        let Reply::List(json) = r.reply("GET", "/scene/__list") else {
            panic!("no list");
        };
        assert_eq!(json, r#"["models/Box 1.3d","s.xml"]"#);
    }

    #[test]
    fn nothing_outside_the_two_folders_is_served() {
        let (_t, r) = routes();
        for url in [
            "/../secret.txt",
            "/scene/../secret.txt",
            "/%2e%2e/secret.txt",
            "/scene/%2E%2E/secret.txt",
            "//etc/passwd",
            "/scene/",
            "/pkg",
            "/missing.js",
        ] {
            assert_eq!(r.reply("GET", url), Reply::NotFound, "{url}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn a_link_that_leads_out_is_refused() {
        let (t, r) = routes();
        std::os::unix::fs::symlink(t.path().join("secret.txt"), t.path().join("scene/out.txt"))
            .unwrap();
        assert_eq!(r.reply("GET", "/scene/out.txt"), Reply::NotFound);
    }
}
