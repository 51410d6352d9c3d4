//! What loading recovered from, kept for the viewer's list and printed
//! once through `tracing` as it happens.

use tracing::warn;

/// The renderer's warnings since its last (re)load, in order.
#[derive(Default)]
pub(crate) struct Warnings {
    list: Vec<String>,
}

impl Warnings {
    /// Prints `message` and keeps it.
    pub fn push(&mut self, message: String) {
        warn!("{message}");
        self.list.push(message);
    }

    /// Keeps `message` without printing it (the scene loader already did).
    pub fn keep(&mut self, message: String) {
        self.list.push(message);
    }

    /// Forgets every warning, before a (re)load.
    pub fn clear(&mut self) {
        self.list.clear();
    }

    /// Every warning kept, in order.
    pub fn all(&self) -> &[String] {
        &self.list
    }
}
