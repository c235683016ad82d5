//! Progress of a long benchmark run on stderr: on a terminal an
//! `indicatif` bar with the step count, the time per step and the time
//! left; otherwise (a log, CI) one line per finished step, as before.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Progress over a known number of steps.
pub struct Steps {
    bar: Option<ProgressBar>,
}

impl Steps {
    /// Progress over `total` steps of the run `label`.
    pub fn new(label: &str, total: u64) -> Steps {
        if !std::io::stderr().is_terminal() {
            return Steps { bar: None };
        }
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} steps, {elapsed} so far, ETA {eta}",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_prefix(label.to_string());
        bar.tick();
        Steps { bar: Some(bar) }
    }

    /// One step done, said by `message` (above the bar, or as a line).
    pub fn done(&self, message: &str) {
        match &self.bar {
            Some(bar) => {
                bar.println(message);
                bar.inc(1);
            }
            None => eprintln!("{message}"),
        }
    }

    /// A message that is no step.
    pub fn say(&self, message: &str) {
        match &self.bar {
            Some(bar) => bar.println(message),
            None => eprintln!("{message}"),
        }
    }
}

impl Drop for Steps {
    fn drop(&mut self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
