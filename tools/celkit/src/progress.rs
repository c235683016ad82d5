//! Progress on stderr (`indicatif`): a bar with the count, the rate and
//! the time left, for every batch and every long single job, drawn only on
//! a terminal and never under `-q`. While a bar is drawn, every message
//! line goes above it ([`line`]), so the two never mix.

use std::io::{IsTerminal, Write};
use std::sync::Mutex;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The bar on screen, if any, for [`line`] to print above.
static SHOWN: Mutex<Option<ProgressBar>> = Mutex::new(None);

/// A progress bar over a known amount of work.
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    /// A bar over `total` files of a batch (`lint 12/40 files`); nothing
    /// for one file.
    pub fn new(label: &'static str, total: usize) -> Progress {
        Progress::of(label, total as u64, "files", total > 1)
    }

    /// A bar over `total` units of one job or a batch (`render 512/4096 rows`),
    /// drawn when `worth_showing`.
    pub fn of(label: &str, total: u64, unit: &str, worth_showing: bool) -> Progress {
        let shown = worth_showing && !crate::global::quiet() && std::io::stderr().is_terminal();
        if !shown {
            return Progress {
                bar: ProgressBar::hidden(),
            };
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        let template =
            format!("{{prefix}} [{{bar:30}}] {{pos}}/{{len}} {unit}, {{per_sec}}, ETA {{eta}}");
        if let Ok(style) = ProgressStyle::with_template(&template) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_prefix(label.to_string());
        bar.tick();
        *shown_bar() = Some(bar.clone());
        Progress { bar }
    }

    /// One more unit done.
    pub fn tick(&self) {
        self.bar.inc(1);
    }

    /// `n` more units done.
    pub fn add(&self, n: u64) {
        self.bar.inc(n);
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
        let mut shown = shown_bar();
        if shown.as_ref().is_some_and(|b| b.is_finished()) {
            *shown = None;
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

fn shown_bar() -> std::sync::MutexGuard<'static, Option<ProgressBar>> {
    SHOWN.lock().unwrap_or_else(|e| e.into_inner())
}

/// Writes one message line on stderr, above the bar when one is drawn; a
/// closed stderr drops it.
pub fn line(text: std::fmt::Arguments) {
    let write = || {
        let _ = writeln!(std::io::stderr(), "{text}");
    };
    let bar = shown_bar().clone();
    match bar {
        Some(bar) => bar.suspend(write),
        None => write(),
    }
}
