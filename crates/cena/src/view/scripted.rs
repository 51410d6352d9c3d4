//! Carrying out an input script's events at their frames, through the same
//! viewer methods that the keyboard and mouse use.

use super::app::Running;
use super::input_script::{Button as SButton, Command, Event, Script};
use anyhow::{Context as _, bail};
use cena_view::Button;
use std::time::{Duration, Instant};

/// Pointer moves a scripted drag is split into, so it looks like a real one.
const DRAG_STEPS: u32 = 8;

fn button(b: SButton) -> Button {
    match b {
        SButton::Left => Button::Left,
        SButton::Right => Button::Right,
        SButton::Middle => Button::Middle,
    }
}

/// Runs the events of the current frame.
pub(super) fn apply(r: &mut Running, script: &Script) -> anyhow::Result<()> {
    let frame = r.core.viewer.frames;
    let events: Vec<Event> = script.at(frame).cloned().collect();
    for e in events {
        run(r, &e).with_context(|| format!("script line {} (frame {})", e.line, e.frame))?;
    }
    Ok(())
}

fn run(r: &mut Running, e: &Event) -> anyhow::Result<()> {
    let renderer = &r.renderer;
    let v = &mut r.core.viewer;
    match &e.command {
        Command::Key(k) => {
            v.key(*k, true, renderer);
            v.key(*k, false, renderer);
        }
        Command::KeyDown(k) => v.key(*k, true, renderer),
        Command::KeyUp(k) => v.key(*k, false, renderer),
        Command::Drag {
            from,
            to,
            button: b,
        } => {
            v.pointer_moved(*from);
            v.button(button(*b), true, renderer);
            for i in 1..=DRAG_STEPS {
                v.pointer_moved(from.lerp(*to, i as f32 / DRAG_STEPS as f32));
            }
            v.button(button(*b), false, renderer);
        }
        Command::Scroll(lines) => v.scroll(*lines),
        Command::Click(p) => {
            v.pointer_moved(*p);
            // The click picks against this frame's instances.
            v.instances = v.scene.world_transforms(v.clock.time);
            v.click(*p, renderer);
        }
        Command::Move(p) => v.pointer_moved(*p),
        Command::Edit { target, source } => {
            let text = std::fs::read(source)
                .with_context(|| format!("cannot read {}", source.display()))?;
            std::fs::write(target, text)
                .with_context(|| format!("cannot write {}", target.display()))?;
            println!("edited {}", target.display());
        }
        Command::WaitReload { timeout_ms } => wait_reload(r, *timeout_ms)?,
        Command::Screenshot(path) => r
            .core
            .viewer
            .screenshots
            .push(cena_view::Screenshot::To(path.clone())),
        Command::Note(text) => println!("note (frame {}): {text}", e.frame),
        Command::Editing(c) => super::edit_script::run(r, c)?,
    }
    Ok(())
}

/// Holds the frame until the watcher has seen a change and the reload has
/// run (good or bad), so a script's next frames show its outcome.
fn wait_reload(r: &mut Running, timeout_ms: u64) -> anyhow::Result<()> {
    if r.watcher.is_none() {
        bail!("wait-reload: hot reload is not running (the file watcher failed to start)");
    }
    let start = Instant::now();
    let before = r.core.viewer.reloads;
    while r.core.viewer.reloads == before {
        if start.elapsed() > Duration::from_millis(timeout_ms) {
            bail!("wait-reload: no reload within {timeout_ms} ms");
        }
        r.poll_reload(Instant::now());
        std::thread::sleep(Duration::from_millis(5));
    }
    Ok(())
}
