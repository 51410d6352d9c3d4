//! The page around the canvas: `document.body.dataset` for tests, and the
//! `#messages` list where warnings and errors show with their source line.

use wasm_bindgen::JsValue;

/// The browser window; a page without one cannot run this module at all.
pub fn window() -> web_sys::Window {
    web_sys::window().expect("a browser window")
}

/// The page's document, there whenever a window is.
pub fn document() -> web_sys::Document {
    window().document().expect("a document")
}

/// Milliseconds since navigation start, the clock tests read too.
pub fn now_ms() -> f64 {
    window().performance().map_or(0.0, |p| p.now())
}

/// A JavaScript exception as text for a message.
pub fn js(e: JsValue) -> String {
    e.as_string()
        .or_else(|| js_sys::JSON::stringify(&e).ok().and_then(|s| s.as_string()))
        .unwrap_or_else(|| format!("{e:?}"))
}

/// `document.body.dataset[key] = value`: what the browser test waits on.
pub fn set_data(key: &str, value: &str) {
    if let Some(body) = document().body() {
        let _ = body.dataset().set(key, value);
    }
}

/// Empties `#messages` and the error flag, before a new scene is loaded.
pub fn clear_messages() {
    if let Some(list) = document().get_element_by_id("messages") {
        list.set_text_content(None);
    }
    if let Some(body) = document().body() {
        body.dataset().delete("error");
    }
}

/// A warning or note in `#messages` (and the console). Multi-line text
/// (a message and its source line with a caret) keeps its lines: the list
/// is `white-space: pre`.
pub fn show_message(text: &str) {
    web_sys::console::warn_1(&text.into());
    add_line(text, "warning");
}

/// An error that stopped a load or the page: in `#messages` and in
/// `dataset.error`. Whatever was drawn before stays on the canvas.
pub fn show_error(text: &str) {
    web_sys::console::error_1(&text.into());
    set_data("error", text);
    add_line(text, "error");
}

fn add_line(text: &str, class: &str) {
    let Some(list) = document().get_element_by_id("messages") else {
        return;
    };
    if let Ok(line) = document().create_element("div") {
        line.set_class_name(class);
        line.set_text_content(Some(text));
        let _ = list.append_child(&line);
    }
}

/// Sets the text of the element with this id, if the page has it.
pub fn set_text(id: &str, text: &str) {
    if let Some(e) = document().get_element_by_id(id) {
        e.set_text_content(Some(text));
    }
}
