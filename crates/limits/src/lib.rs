//! Resource limits of celkit's readers. Assets come from outside (artists,
//! outsourcers, CI uploads), so no count or size read from a file may make
//! celkit allocate more than the budget allows: a 1 KB glTF can declare
//! zero-filled accessors of millions of elements, a 260 KB PNG can declare
//! 8192² texels, a compressed meshopt stream can expand 64×. Every reader
//! charges the bytes it is about to allocate to a [`Meter`] *before* it
//! allocates them, and stops with [`OverBudget`] (naming what it was
//! reading) when the charge would pass the budget.
//!
//! One budget ([`MemoryBudget`], 2 GiB by default) applies to each input
//! file on its own: everything decoded from it (accessors, meshopt output,
//! buffers held in memory, images) and what a command derives from those
//! per vertex or per texel (the renderer's geometry and textures, the
//! line-ink analysis). It is a ledger of those allocations, not a cap on
//! the process: fixed costs (the program, a frame buffer sized by flags,
//! scratch space bounded by the file's own length) are not charged.
//!
//! Images are decoded in one place, [`decode_image`]: the header is read
//! first, its size checked against [`ImageLimits`] and its decoded bytes
//! charged, and only then do the pixels decode (under the `image` crate's
//! own allocation limit, so a decoder's scratch space is bounded too).
//!
//! Its own crate because the glTF reader (`cel-scene`) and the texture
//! tools (`cel-texpack`) both decode images under it and neither may
//! depend on the other.
//!
//! ```
//! use cel_limits::MemoryBudget;
//! let budget: MemoryBudget = "1K".parse().unwrap();
//! let meter = budget.meter();
//! meter.charge(1000, || "an accessor".into()).unwrap();
//! let e = meter.charge(100, || "/accessors/1".into()).unwrap_err();
//! assert_eq!(e.to_string(), "/accessors/1 needs 100 B, which passes the memory budget of 1 KiB (1000 B already used)");
//! meter.release(1000);
//! assert!(meter.charge(100, || "/accessors/1".into()).is_ok());
//! ```

use std::fmt;
use std::str::FromStr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

mod image_decode;

pub use image_decode::{decode_image, ImageLimitError, ImageLimits};

/// The default budget: 2 GiB per input file.
pub const DEFAULT_MAX_MEMORY: u64 = 2 << 30;

/// How much memory the decoding of one input may take, in bytes. A plain
/// option: copy it into each reader's options; [`MemoryBudget::meter`]
/// starts the tally of one input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct MemoryBudget {
    /// The most bytes charged at once.
    pub max_bytes: u64,
}

impl Default for MemoryBudget {
    /// [`DEFAULT_MAX_MEMORY`].
    fn default() -> Self {
        MemoryBudget {
            max_bytes: DEFAULT_MAX_MEMORY,
        }
    }
}

impl MemoryBudget {
    /// A budget of `max_bytes`.
    pub const fn bytes(max_bytes: u64) -> MemoryBudget {
        MemoryBudget { max_bytes }
    }

    /// A new tally against this budget, for one input.
    pub fn meter(self) -> Arc<Meter> {
        Arc::new(Meter::new(self))
    }
}

/// Why a budget text did not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{0}` is not a memory size: give bytes or a number with K, M, G or T (powers of 1024), such as 512M or 4G")]
pub struct BadSize(pub String);

impl FromStr for MemoryBudget {
    type Err = BadSize;

    /// Bytes (`1048576`) or a number with a binary unit: `K`, `M`, `G`,
    /// `T`, optionally followed by `iB` or `B` (`512M`, `1.5GiB`, `4G`).
    fn from_str(text: &str) -> Result<Self, BadSize> {
        let bad = || BadSize(text.to_string());
        let t = text.trim();
        let t = t
            .strip_suffix("iB")
            .or_else(|| t.strip_suffix('B'))
            .unwrap_or(t);
        let (number, shift) = match t.char_indices().last() {
            Some((i, c)) if c.is_ascii_alphabetic() => {
                let shift = match c.to_ascii_uppercase() {
                    'K' => 10,
                    'M' => 20,
                    'G' => 30,
                    'T' => 40,
                    _ => return Err(bad()),
                };
                (&t[..i], shift)
            }
            _ => (t, 0),
        };
        let value: f64 = number.trim().parse().map_err(|_| bad())?;
        let bytes = value * (1u64 << shift) as f64;
        if !bytes.is_finite() || bytes < 1.0 || bytes >= u64::MAX as f64 {
            return Err(bad());
        }
        Ok(MemoryBudget::bytes(bytes as u64))
    }
}

impl fmt::Display for MemoryBudget {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        Bytes(self.max_bytes).fmt(f)
    }
}

/// A byte count printed with a binary unit (`2 GiB`, `1.5 MiB`, `100 B`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bytes(pub u64);

impl fmt::Display for Bytes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const UNITS: [&str; 5] = ["B", "KiB", "MiB", "GiB", "TiB"];
        let mut value = self.0 as f64;
        let mut unit = 0;
        while value >= 1024.0 && unit < UNITS.len() - 1 {
            value /= 1024.0;
            unit += 1;
        }
        if unit == 0 || value.fract() == 0.0 {
            write!(f, "{value} {}", UNITS[unit])
        } else {
            write!(f, "{value:.1} {}", UNITS[unit])
        }
    }
}

/// The tally of one input against its budget. Shared (`Arc`) by every
/// reader of that input, on any thread.
#[derive(Debug)]
pub struct Meter {
    budget: MemoryBudget,
    used: AtomicU64,
}

/// A charge that would have passed the budget: nothing was allocated.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what} needs {}, which passes the memory budget of {budget} ({} already used)", Bytes(*.bytes), Bytes(*.used))]
pub struct OverBudget {
    /// What was being read (a JSON pointer, an image, a step).
    pub what: String,
    /// The bytes it needed.
    pub bytes: u64,
    /// The bytes already charged.
    pub used: u64,
    /// The budget.
    pub budget: MemoryBudget,
}

impl Meter {
    /// A tally at zero against `budget` (usually shared: see
    /// [`MemoryBudget::meter`]).
    pub const fn new(budget: MemoryBudget) -> Meter {
        Meter {
            budget,
            used: AtomicU64::new(0),
        }
    }

    /// The budget this meter counts against.
    pub fn budget(&self) -> MemoryBudget {
        self.budget
    }

    /// Bytes charged so far (less those released).
    pub fn used(&self) -> u64 {
        self.used.load(Ordering::Relaxed)
    }

    /// Charges `bytes` about to be allocated for `what` (called only when
    /// the charge fails); fails, charging nothing, when the total would pass
    /// the budget.
    pub fn charge(&self, bytes: u64, what: impl FnOnce() -> String) -> Result<(), OverBudget> {
        let max = self.budget.max_bytes;
        self.used
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |used| {
                used.checked_add(bytes).filter(|&total| total <= max)
            })
            .map(|_| ())
            .map_err(|used| OverBudget {
                what: what(),
                bytes,
                used,
                budget: self.budget,
            })
    }

    /// Charges `count` items of `size` bytes each (the product checked for
    /// overflow, which counts as over the budget).
    pub fn charge_items(
        &self,
        count: u64,
        size: u64,
        what: impl FnOnce() -> String,
    ) -> Result<(), OverBudget> {
        self.charge(count.saturating_mul(size), what)
    }

    /// Gives back `bytes` charged earlier, once they are freed.
    pub fn release(&self, bytes: u64) {
        let _ = self
            .used
            .fetch_update(Ordering::Relaxed, Ordering::Relaxed, |used| {
                Some(used.saturating_sub(bytes))
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_in_binary_units() {
        let b = |s: &str| s.parse::<MemoryBudget>().map(|b| b.max_bytes);
        assert_eq!(b("2G"), Ok(2 << 30));
        assert_eq!(b("2GiB"), Ok(2 << 30));
        assert_eq!(b("512m"), Ok(512 << 20));
        assert_eq!(b("1.5K"), Ok(1536));
        assert_eq!(b("100"), Ok(100));
        assert_eq!(b("100B"), Ok(100));
        for bad in ["", "G", "2X", "-1G", "0", "1e30T", "nanG"] {
            assert!(b(bad).is_err(), "{bad}");
        }
        assert_eq!(MemoryBudget::default().to_string(), "2 GiB");
        assert_eq!(Bytes(1536 << 10).to_string(), "1.5 MiB");
    }

    #[test]
    fn a_charge_past_the_budget_fails_and_charges_nothing() {
        let meter = MemoryBudget::bytes(100).meter();
        meter.charge(60, || "a".into()).unwrap();
        let e = meter.charge(41, || "b".into()).unwrap_err();
        assert_eq!((e.bytes, e.used, e.what.as_str()), (41, 60, "b"));
        assert_eq!(meter.used(), 60);
        meter.charge(40, || "c".into()).unwrap();
        assert!(meter.charge_items(u64::MAX, 2, || "d".into()).is_err());
        assert!(meter.charge(u64::MAX, || "e".into()).is_err());
        meter.release(1000);
        assert_eq!(meter.used(), 0);
    }
}
