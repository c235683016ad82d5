//! A one-line progress count on stderr for batches (`texcheck 12/40`),
//! shown only on a terminal and only once the batch has run for a second.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Counts finished items of a batch and redraws the count.
pub struct Progress {
    label: &'static str,
    total: usize,
    done: AtomicUsize,
    start: Instant,
    shown: Mutex<bool>,
    enabled: bool,
}

impl Progress {
    /// A counter over `total` items; silent off a terminal or for one item.
    pub fn new(label: &'static str, total: usize) -> Progress {
        Progress {
            label,
            total,
            done: AtomicUsize::new(0),
            start: Instant::now(),
            shown: Mutex::new(false),
            enabled: total > 1 && std::io::stderr().is_terminal(),
        }
    }

    /// One more item done.
    pub fn tick(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if !self.enabled || self.start.elapsed() < Duration::from_secs(1) {
            return;
        }
        if let Ok(mut shown) = self.shown.lock() {
            *shown = true;
            let mut stderr = std::io::stderr();
            let _ = write!(stderr, "\r{} {done}/{}", self.label, self.total);
            let _ = stderr.flush();
        }
    }

    /// Clears the line, if anything was drawn.
    pub fn finish(&self) {
        if self.shown.lock().map(|s| *s).unwrap_or(false) {
            let _ = write!(
                std::io::stderr(),
                "\r{}\r",
                " ".repeat(self.label.len() + 24)
            );
        }
    }
}
