//! Units of cached work: what a command hands the cache for each model of
//! a batch (or for its whole run), and what a hit gives back.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::SystemTime;

use anyhow::Result;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::key::KeyBuilder;
use super::Cache;
use crate::{common, guard, invocation};

/// What one unit returned, and the files it wrote.
pub struct Done<T> {
    /// What the unit returned (kept in the cache entry as JSON).
    pub value: T,
    /// The outputs it wrote.
    pub wrote: Vec<PathBuf>,
}

/// Where a unit's list of read files comes from.
pub enum Reads {
    /// Listed before the unit runs (a model's referenced files): for the
    /// units of a batch, which run side by side.
    Listed(Vec<PathBuf>),
    /// Whatever the run read, from the [`guard`]: for a unit that is the
    /// whole run.
    Recorded,
}

/// What a whole run printed and its exit code, replayed on a hit.
#[derive(Debug, Default, Serialize, Deserialize)]
pub struct Replay {
    /// Standard output.
    pub stdout: String,
    /// Warnings on standard error (shown under `-q` too).
    pub warnings: Vec<String>,
    /// Notes on standard error ("wrote …"), silent under `-q`.
    pub notes: Vec<String>,
    /// The exit code.
    pub exit: u8,
}

impl Replay {
    /// Prints the run's output again and gives its exit code.
    pub fn play(self) -> Result<ExitCode> {
        for line in &self.warnings {
            log!("{line}");
        }
        for line in &self.notes {
            info!("{line}");
        }
        if !self.stdout.is_empty() {
            common::emit(None, &self.stdout)?;
        }
        Ok(ExitCode::from(self.exit))
    }
}

/// Runs `work`, the whole run of a command on `inputs` (every option of
/// the command, and the bytes of `inputs` and `shared`, key it), as one
/// unit of the cache; on a hit its output is replayed.
pub fn whole_run(
    inputs: &[&Path],
    shared: &[&Path],
    work: impl FnOnce() -> Result<Replay>,
) -> Result<ExitCode> {
    let units = Units::new(&[], shared)?;
    let done = units.run(
        inputs,
        &[],
        || Reads::Recorded,
        || {
            Ok(Done {
                value: work()?,
                wrote: guard::record().written,
            })
        },
    )?;
    done.value.play()
}

/// The cached units of one run: the cache (when the run has one) and the
/// part of every unit's key that the run shares.
pub struct Units {
    cache: Option<Cache>,
    base: KeyBuilder,
    hits: AtomicUsize,
    runs: AtomicUsize,
}

impl Units {
    /// The units of this run, keyed on the invocation's options except
    /// `skip` (the inputs each unit keys itself, outputs it names as its
    /// destination) and on the files every unit reads (`shared`: a
    /// profile or preset file, a findings report).
    pub fn new(skip: &[&str], shared: &[&Path]) -> Result<Units> {
        let cache = invocation::cache_dir()
            .map(|dir| Cache::open(&dir))
            .transpose()?;
        let build = cache
            .as_ref()
            .map(Cache::build_identity)
            .unwrap_or_default();
        let mut base = KeyBuilder::new(&build, invocation::current(), skip);
        if cache.is_some() {
            // The config decides each file's profile, rules and render
            // settings: its bytes key every unit.
            if let Some(config) = crate::project::config()? {
                base.file("config", config.path())?;
            }
            for file in shared {
                base.file("shared", file)?;
            }
        }
        Ok(Units {
            cache,
            base,
            hits: AtomicUsize::new(0),
            runs: AtomicUsize::new(0),
        })
    }

    /// Runs `work`, the unit of `inputs` with `extra` deciding its outputs
    /// too (the output paths or folder they are named from, a pack's
    /// settings), unless the cache has a valid entry for it: then its
    /// outputs are restored, the files it read are noted with the
    /// [`guard`], and its value returned. `reads` is asked only when the
    /// run has a cache.
    pub fn run<T: Serialize + DeserializeOwned>(
        &self,
        inputs: &[&Path],
        extra: &[String],
        reads: impl FnOnce() -> Reads,
        work: impl FnOnce() -> Result<Done<T>>,
    ) -> Result<Done<T>> {
        let Some(cache) = &self.cache else {
            return work();
        };
        let Some(key) = self.key(inputs, extra) else {
            return work();
        };
        let label = inputs.first().map_or_else(
            || invocation::current().command.clone(),
            |p| p.display().to_string(),
        );
        if let Some(done) = self.restore(cache, &key, inputs)? {
            self.hits.fetch_add(1, Ordering::Relaxed);
            info!("{label}: cache hit");
            return Ok(done);
        }
        self.runs.fetch_add(1, Ordering::Relaxed);
        let started = SystemTime::now();
        let listed = reads();
        let done = work()?;
        let mut read = match listed {
            Reads::Listed(files) => files,
            Reads::Recorded => guard::record().read,
        };
        // The key holds the unit's own inputs already: no need to hash them
        // twice, but one that changed while the unit ran is not stored either.
        let changed = inputs.iter().any(|i| {
            std::fs::metadata(i)
                .and_then(|m| m.modified())
                .map_or(true, |t| t > started)
        });
        let keyed: Vec<PathBuf> = inputs
            .iter()
            .filter_map(|i| std::fs::canonicalize(i).ok())
            .collect();
        read.retain(|r| std::fs::canonicalize(r).map_or(true, |r| !keyed.contains(&r)));
        let stored = match changed {
            true => Ok(false),
            false => serde_json::to_value(&done.value)
                .map_err(anyhow::Error::from)
                .and_then(|payload| cache.store(&key, &read, &done.wrote, payload, started)),
        };
        match stored {
            Ok(true) => {}
            Ok(false) => log!("{label}: not cached: an input changed while it ran"),
            Err(error) => log!("{label}: warning: not cached: {error:#}"),
        }
        Ok(done)
    }

    fn key(&self, inputs: &[&Path], extra: &[String]) -> Option<String> {
        let mut key = self.base.clone();
        for input in inputs {
            key.file("input", input).ok()?;
        }
        for part in extra {
            key.part("extra", part);
        }
        Some(key.finish())
    }

    /// Restores the entry of `key`, if it is valid.
    fn restore<T: DeserializeOwned>(
        &self,
        cache: &Cache,
        key: &str,
        inputs: &[&Path],
    ) -> Result<Option<Done<T>>> {
        let Some(hit) = cache.lookup(key) else {
            return Ok(None);
        };
        let Ok(value) = serde_json::from_value::<T>(hit.payload) else {
            return Ok(None);
        };
        for input in inputs {
            guard::reading_input(input);
        }
        for input in &hit.inputs {
            guard::reading(input);
        }
        let mut wrote = Vec::new();
        for (path, bytes) in hit.outputs {
            common::write_atomic(&path, &bytes)?;
            wrote.push(path);
        }
        Ok(Some(Done { value, wrote }))
    }

    /// Says how many units the cache restored and how many ran.
    pub fn finish(&self) {
        if let Some(cache) = &self.cache {
            info!(
                "celkit: cache {}: {} hit(s), {} run(s)",
                cache.dir().display(),
                self.hits.load(Ordering::Relaxed),
                self.runs.load(Ordering::Relaxed)
            );
        }
    }
}
