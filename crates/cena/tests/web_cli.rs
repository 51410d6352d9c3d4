//! `cena web` serves the browser build and a scene folder on 127.0.0.1:
//! the page, its wasm with the type browsers need, the scene's files and
//! their list, and nothing outside; without a build it says how to make one.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};

/// Kills the server when the test ends, passing or not.
struct Server(Child);

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// One HTTP/1.1 GET: the status line, the headers and the body.
fn get(port: u16, path: &str) -> (String, String, Vec<u8>) {
    let mut s = TcpStream::connect(("127.0.0.1", port)).expect("the server accepts");
    let request = format!("GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    s.write_all(request.as_bytes()).unwrap();
    let mut all = Vec::new();
    s.read_to_end(&mut all).unwrap();
    let split = all
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .unwrap_or_else(|| {
            panic!(
                "{path}: no complete response in {:?}",
                String::from_utf8_lossy(&all)
            )
        });
    let head = String::from_utf8_lossy(&all[..split]).into_owned();
    let (status, headers) = head.split_once("\r\n").unwrap_or((&head, ""));
    (
        status.to_string(),
        headers.to_lowercase(),
        all[split + 4..].to_vec(),
    )
}

#[test]
fn it_serves_the_page_the_wasm_and_the_scene_and_nothing_else() {
    let t = tempfile::tempdir().unwrap();
    let dist = t.path().join("dist");
    let scene = t.path().join("kit");
    std::fs::create_dir_all(dist.join("pkg")).unwrap();
    std::fs::create_dir_all(scene.join("models")).unwrap();
    std::fs::write(
        dist.join("index.html"),
        "<!doctype html><title>cena</title>",
    )
    .unwrap();
    std::fs::write(dist.join("pkg/cena_web_bg.wasm"), b"\0asm\x01\0\0\0").unwrap();
    std::fs::write(scene.join("test_1_1.xml"), "<world/>").unwrap();
    std::fs::write(scene.join("models/plane.3d"), "0\n0\n").unwrap();
    std::fs::write(t.path().join("secret.txt"), "private").unwrap();

    let mut child = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["web", "--port", "0", "--dist"])
        .arg(&dist)
        .arg(&scene)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("cena runs");
    let stdout = child.stdout.take().expect("piped stdout");
    let _server = Server(child);
    let mut line = String::new();
    // Kept open for the whole test, as a terminal would be.
    let mut reader = BufReader::new(stdout);
    reader.read_line(&mut line).unwrap();
    // "serving … on http://127.0.0.1:PORT/?scene=/scene/test_1_1.xml (…)"
    let url = line
        .split_whitespace()
        .find(|w| w.starts_with("http://127.0.0.1:"))
        .unwrap_or_else(|| panic!("no address in {line:?}"));
    assert!(
        url.ends_with("/?scene=/scene/test_1_1.xml"),
        "the folder's one scene is not opened: {line}"
    );
    let port: u16 = url["http://127.0.0.1:".len()..]
        .split('/')
        .next()
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no port in {url}"));

    let (status, headers, body) = get(port, "/?time=30&paused");
    assert!(status.contains("200"), "{status}");
    assert!(headers.contains("content-type: text/html"), "{headers}");
    assert!(body.starts_with(b"<!doctype html>"));

    let (status, headers, _) = get(port, "/pkg/cena_web_bg.wasm");
    assert!(status.contains("200"), "{status}");
    assert!(
        headers.contains("content-type: application/wasm"),
        "{headers}"
    );

    let (status, _, body) = get(port, "/scene/models/plane.3d");
    assert!(status.contains("200"), "{status}");
    assert_eq!(body, b"0\n0\n");

    let (_, headers, body) = get(port, "/scene/__list");
    assert!(headers.contains("application/json"), "{headers}");
    assert_eq!(
        String::from_utf8_lossy(&body),
        r#"["models/plane.3d","test_1_1.xml"]"#
    );

    for path in ["/../secret.txt", "/scene/%2e%2e/secret.txt", "/nothing.js"] {
        let (status, _, body) = get(port, path);
        assert!(status.contains("404"), "{path}: {status}");
        assert!(
            !String::from_utf8_lossy(&body).contains("private"),
            "{path} leaked"
        );
    }
}

#[test]
fn without_a_build_it_says_how_to_make_one() {
    let t = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_cena"))
        .args(["web", "--port", "0", "--dist"])
        .arg(t.path())
        .output()
        .expect("cena runs");
    assert_eq!(out.status.code(), Some(2), "a usage error");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("index.html") && err.contains("scripts/build-web.sh"),
        "{err}"
    );
}
