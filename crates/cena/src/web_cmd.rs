//! `cena web [SCENE] [--port N]`: serves the browser build (`web/dist/`,
//! made by `scripts/build-web.sh`) and, optionally, a local scene folder,
//! to this machine only (127.0.0.1), so a browser can open a scene without
//! a copy on a web host.
//!
//! What the server maps is in [`crate::web_serve`]; this module finds the
//! folders, binds the port and prints the address to open.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context;

use crate::UsageError;
use crate::web_serve::{Routes, serve};

/// Arguments of `cena web`.
#[derive(clap::Args, Debug, Clone)]
pub struct Args {
    /// A scene file, or a folder of scenes, to serve under /scene/ and open
    /// in the page (its models and textures are served beside it).
    pub scene: Option<PathBuf>,
    /// The port on 127.0.0.1 (0: any free one, printed).
    #[arg(long, default_value_t = 8080)]
    pub port: u16,
    /// The browser build to serve (default: `web/dist` of the sources this
    /// binary was built from, else beside the executable, else `./web/dist`).
    #[arg(long, value_name = "DIR")]
    pub dist: Option<PathBuf>,
}

/// Runs `cena web` until interrupted.
pub fn run(args: Args) -> anyhow::Result<()> {
    let dist = match args.dist {
        Some(d) if d.join("index.html").is_file() => d,
        Some(d) => {
            return Err(UsageError(format!(
                "--dist {}: expected a folder with index.html (the output of scripts/build-web.sh)",
                d.display()
            ))
            .into());
        }
        None => find_dist()?,
    };
    let (scene_dir, open) = match &args.scene {
        None => (None, String::new()),
        Some(p) => scene_root(p)?,
    };
    let routes = Routes::new(&dist, scene_dir.as_deref())?;
    let server = tiny_http::Server::http(("127.0.0.1", args.port))
        .map_err(|e| anyhow::anyhow!("cannot listen on 127.0.0.1:{}: {e}", args.port))?;
    let addr = server
        .server_addr()
        .to_ip()
        .context("the server has no IP address")?;
    let mut said = format!(
        "serving {} on http://{addr}/{open} (this machine only; Ctrl+C stops)\n",
        crate::demo::tidy_path(&dist).display()
    );
    if let Some(dir) = &scene_dir {
        said += &format!(
            "  {} is under http://{addr}/scene/\n",
            crate::demo::tidy_path(dir).display()
        );
    }
    // Not println!: a reader that went away (`cena web | head -1`) must not
    // stop the server.
    let mut out = std::io::stdout();
    let _ = out.write_all(said.as_bytes()).and_then(|()| out.flush());
    serve(&server, &routes);
    Ok(())
}

/// The folder to serve under /scene/ and the page's query that opens the
/// scene: a file's folder and `?scene=/scene/NAME`, or a folder and, when
/// it holds one scene at its top, that one.
fn scene_root(p: &Path) -> anyhow::Result<(Option<PathBuf>, String)> {
    if p.is_file() {
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        return Ok((Some(dir), format!("?scene=/scene/{}", query_escape(&name))));
    }
    if p.is_dir() {
        let xml: Vec<String> = std::fs::read_dir(p)
            .with_context(|| format!("cannot list {}", p.display()))?
            .flatten()
            .filter_map(|e| e.file_name().into_string().ok())
            .filter(|n| n.to_ascii_lowercase().ends_with(".xml"))
            .collect();
        let open = match xml.as_slice() {
            [one] => format!("?scene=/scene/{}", query_escape(one)),
            _ => String::new(),
        };
        return Ok((Some(p.to_path_buf()), open));
    }
    Err(UsageError(format!(
        "{}: expected a scene file or a folder of scenes, found nothing there",
        p.display()
    ))
    .into())
}

/// Percent-escapes what a query value may not hold as is.
fn query_escape(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.~/".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// `web/dist`: next to the sources this binary was built from, then beside
/// the executable (an unpacked release), then in the current folder.
fn find_dist() -> anyhow::Result<PathBuf> {
    let tried: Vec<PathBuf> = crate::demo::install_roots()
        .iter()
        .map(|r| r.join("web/dist"))
        .collect();
    if let Some(found) = tried.iter().find(|d| d.join("index.html").is_file()) {
        return Ok(found.clone());
    }
    let list: Vec<String> = tried
        .iter()
        .map(|p| crate::demo::tidy_path(p).display().to_string())
        .collect();
    Err(UsageError(format!(
        "no browser build found (looked for index.html in {}); run scripts/build-web.sh first, \
         or pass --dist DIR",
        list.join(", ")
    ))
    .into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_name_is_escaped_for_the_query() {
        assert_eq!(query_escape("test_4_6.xml"), "test_4_6.xml");
        assert_eq!(query_escape("my scene&1.xml"), "my%20scene%261.xml");
    }

    #[test]
    fn a_folder_with_one_scene_opens_it() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("only.xml"), "<world/>").unwrap();
        std::fs::write(dir.path().join("box.3d"), "0\n0\n").unwrap();
        let (root, open) = scene_root(dir.path()).unwrap();
        assert_eq!(root.as_deref(), Some(dir.path()));
        assert_eq!(open, "?scene=/scene/only.xml");
        std::fs::write(dir.path().join("other.xml"), "<world/>").unwrap();
        assert_eq!(scene_root(dir.path()).unwrap().1, "");
    }
}
