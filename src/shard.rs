//! Shards of a large study (docs/sharding.md): `rattlelab sweep|map|basins|runup --shard K/N`
//! computes shard K of N of the document's independent runs and prints a [`ShardDoc`];
//! `rattlelab merge` checks that a set of them comes from one document and covers every index
//! exactly once, and prints exactly what one run of the document prints.
//!
//! **The index space** of each job, in the order one run computes and prints it:
//!
//! - `sweep`: the values of the forward branch, then those of the backward one (`direction`
//!   `both`: 2 × `steps` indices; `backward` alone: the values from `to` to `from`). A
//!   continuation sweep chains every value from the one before, so it has one shard only;
//! - `map`: the cells, row-major with y outer (cell k at `x[k mod nx]`, `y[k div nx]`);
//! - `basins`: the rows (ż₀ values) of the grid, each with its `z.steps` cells (the attractors
//!   are numbered over the whole grid, so a shard carries the rows' cell outcomes and the merge
//!   classifies them);
//! - `runup`: the engine speeds.
//!
//! **Shard K of N** (K from 0 to N − 1) holds the contiguous index range
//! `[⌊K M / N⌋, ⌊(K + 1) M / N⌋)` of the M indices: the ranges of the N shards tile `0..M` in
//! order, their lengths differ by at most one, and a shard is empty when N > M.
//!
//! **The shard document** carries the source document's text and its hash (FNV-1a, 64 bits,
//! of the text as read), K, N, its range and M, and its items: for `sweep` and `map` each
//! index's JSON and CSV text exactly as one run prints them, for `basins` the rows' cell outcomes
//! (`crate::orbit::basins::BasinsChunk`), for `runup` the engine speeds' results
//! (`crate::noise::runup::PointResult`). Each index is computed exactly as one run computes it,
//! so the merge is bit for bit what one run prints.

use crate::error::{Allowed, Error, ParamError};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::ops::Range;

/// The largest number of shards N.
pub const MAX_SHARDS: usize = 1_000_000;

/// The value of the `rattlelab` field of a shard document.
pub const SHARD_TAG: &str = "shard";

/// The version of the shard document this build writes and reads.
pub const SHARD_VERSION: u32 = 1;

/// Which shard: `index` K of `count` N, `0 ≤ K < N ≤ MAX_SHARDS`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// K, from 0 to N − 1.
    pub index: usize,
    /// N, from 1 to [`MAX_SHARDS`].
    pub count: usize,
}

fn shard_error(field: &str, text: &str) -> ParamError {
    ParamError::OutOfRange {
        field: field.into(),
        value: f64::NAN,
        allowed: Allowed::words(format!(
            "K/N with whole numbers 0 ≤ K < N ≤ {MAX_SHARDS}, e.g. 0/4 for the first of four \
             shards (got `{text}`)"
        )),
    }
}

impl Shard {
    /// Reads `K/N` (the `--shard` option, named `field` in errors).
    pub fn parse(text: &str, field: &str) -> Result<Shard, ParamError> {
        let (k, n) = text
            .split_once('/')
            .ok_or_else(|| shard_error(field, text))?;
        let whole = |s: &str| {
            let s = s.trim();
            (!s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()))
                .then(|| s.parse::<usize>().ok())
                .flatten()
        };
        match (whole(k), whole(n)) {
            (Some(index), Some(count)) if index < count && count <= MAX_SHARDS => {
                Ok(Shard { index, count })
            }
            _ => Err(shard_error(field, text)),
        }
    }

    /// The indices of this shard among `total`: `[⌊K M / N⌋, ⌊(K + 1) M / N⌋)`.
    pub fn range(self, total: usize) -> Range<usize> {
        let at = |k: usize| ((k as u128 * total as u128) / self.count as u128) as usize;
        at(self.index)..at(self.index + 1)
    }
}

/// FNV-1a (64 bits) of `text`, as 16 lower-case hex digits: the shard's check that every shard
/// of a merge comes from the same document (not a cryptographic hash).
pub fn document_hash(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// A shard document, as `--shard K/N` prints it and `rattlelab merge` reads it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShardDoc {
    /// Always `"shard"`.
    pub rattlelab: String,
    /// [`SHARD_VERSION`].
    pub version: u32,
    /// The subcommand that made it: `sweep`, `map`, `basins` or `runup`.
    pub command: String,
    /// [`document_hash`] of `document`.
    pub document_hash: String,
    /// K.
    pub shard: usize,
    /// N.
    pub shards: usize,
    /// First index of the shard's range.
    pub from: usize,
    /// One past its last index.
    pub to: usize,
    /// M, the indices of the whole job.
    pub total: usize,
    /// The source document's text, as read.
    pub document: String,
    /// The items: one per index for `sweep`, `map` and `runup`; for `basins` one chunk of rows
    /// (none for an empty range).
    pub items: Vec<Value>,
}

impl ShardDoc {
    /// The shard `shard` of `command` over `total` indices of `document`, with its items.
    pub fn new(
        command: &str,
        document: &str,
        shard: Shard,
        total: usize,
        items: Vec<Value>,
    ) -> ShardDoc {
        let r = shard.range(total);
        ShardDoc {
            rattlelab: SHARD_TAG.into(),
            version: SHARD_VERSION,
            command: command.into(),
            document_hash: document_hash(document),
            shard: shard.index,
            shards: shard.count,
            from: r.start,
            to: r.end,
            total,
            document: document.into(),
            items,
        }
    }

    /// Reads a shard document from file `name` (named in errors).
    pub fn from_json(text: &str, name: &str) -> Result<ShardDoc, ParamError> {
        let d: ShardDoc = serde_json::from_str(text).map_err(|e| ParamError::Parse {
            path: name.into(),
            message: format!("not a shard document of rattlelab ({e})"),
        })?;
        if d.rattlelab != SHARD_TAG || d.version != SHARD_VERSION {
            return Err(mismatch(
                name,
                format!(
                    "a shard document of version {SHARD_VERSION} (`\"rattlelab\": \"shard\"`; got \
                     `{}` version {})",
                    d.rattlelab, d.version
                ),
            ));
        }
        if d.shards == 0 || d.shards > MAX_SHARDS || d.shard >= d.shards {
            return Err(mismatch(
                name,
                format!(
                    "a shard K/N with 0 ≤ K < N ≤ {MAX_SHARDS} (it says {}/{})",
                    d.shard, d.shards
                ),
            ));
        }
        if document_hash(&d.document) != d.document_hash {
            return Err(mismatch(
                name,
                format!(
                    "a shard whose document matches its hash {} (the document was changed)",
                    d.document_hash
                ),
            ));
        }
        Ok(d)
    }

    /// This shard's index K and count N.
    pub fn which(&self) -> Shard {
        Shard {
            index: self.shard,
            count: self.shards,
        }
    }
}

fn mismatch(name: &str, allowed: String) -> ParamError {
    ParamError::OutOfRange {
        field: name.into(),
        value: f64::NAN,
        allowed: Allowed::words(allowed),
    }
}

/// The items each shard of `command` must hold for its range `r`.
fn items_expected(command: &str, r: &Range<usize>) -> usize {
    match command {
        "basins" => usize::from(r.end > r.start),
        _ => r.end - r.start,
    }
}

/// Checks that `docs` (read from the files `names`, in the same order) are the N shards of one
/// job of one document, each exactly once, and returns their positions in shard order. Errors
/// name the file at fault, or the shard that is missing with the indices it holds.
pub fn check(docs: &[ShardDoc], names: &[String]) -> Result<Vec<usize>, ParamError> {
    let Some(first) = docs.first() else {
        return Err(ParamError::Missing {
            field: "SHARD".into(),
            reason: " (give every shard document of the job)".into(),
        });
    };
    let n = first.shards;
    let mut slot: Vec<Option<usize>> = vec![None; n];
    for (i, d) in docs.iter().enumerate() {
        let name = &names[i];
        if d.command != first.command {
            return Err(mismatch(
                name,
                format!(
                    "a shard of `{}` as {} (it is of `{}`)",
                    first.command, names[0], d.command
                ),
            ));
        }
        if d.document_hash != first.document_hash || d.document != first.document {
            return Err(mismatch(
                name,
                format!(
                    "a shard of the same document as {} (its document hash is {}, that of {} is {})",
                    names[0], d.document_hash, names[0], first.document_hash
                ),
            ));
        }
        if d.shards != n || d.total != first.total || d.shard >= n {
            return Err(mismatch(
                name,
                format!(
                    "one of {n} shards of {} indices as {} (it is shard {}/{} of {} indices)",
                    first.total, names[0], d.shard, d.shards, d.total
                ),
            ));
        }
        let r = d.which().range(d.total);
        if (d.from, d.to) != (r.start, r.end) || d.items.len() != items_expected(&d.command, &r) {
            return Err(mismatch(
                name,
                format!(
                    "shard {}/{n} of indices {} to {} with {} items (it says {} to {} with {})",
                    d.shard,
                    r.start,
                    r.end,
                    items_expected(&d.command, &r),
                    d.from,
                    d.to,
                    d.items.len()
                ),
            ));
        }
        if let Some(j) = slot[d.shard] {
            return Err(mismatch(
                name,
                format!(
                    "a shard not given before (shard {}/{n} is also {})",
                    d.shard, names[j]
                ),
            ));
        }
        slot[d.shard] = Some(i);
    }
    slot.iter()
        .enumerate()
        .map(|(k, s)| {
            s.ok_or_else(|| {
                let r = Shard { index: k, count: n }.range(first.total);
                ParamError::Missing {
                    field: format!("shard {k}/{n}"),
                    reason: format!(
                        " (indices {} to {} of {}; no file given holds it)",
                        r.start, r.end, first.total
                    ),
                }
            })
        })
        .collect()
}

/// The error when the shards' index count `total` is not the document's `expected`.
pub fn total_error(total: usize, expected: usize) -> Error {
    mismatch(
        "SHARD",
        format!("shards of the document's {expected} indices (they count {total})"),
    )
    .into()
}

/// `f` of every index of `indices`, in parallel natively, in chunks with `progress(done,
/// total)` after each (false cancels with `work`), in order: what one run computes for them.
pub fn compute<U: Send>(
    indices: &[usize],
    f: impl Fn(usize) -> Result<U, Error> + Sync + Send,
    work: &'static str,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Vec<U>, Error> {
    let total = indices.len();
    let res = crate::par::map_progress(indices, |&i| f(i), &mut |done| progress(done, total));
    crate::par::interrupted(res, work)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ranges_of_n_shards_tile_every_index_once_in_order() {
        for total in [0, 1, 2, 7, 10, 41, 1000] {
            for count in [1, 2, 3, 7, 50] {
                let mut next = 0;
                for index in 0..count {
                    let r = Shard { index, count }.range(total);
                    assert_eq!(r.start, next);
                    // Lengths differ by at most one: ⌊M/N⌋ or ⌈M/N⌉.
                    assert!(r.len() == total / count || r.len() == total.div_ceil(count));
                    next = r.end;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn shard_specs_are_read_and_bad_ones_name_the_option() {
        assert_eq!(
            Shard::parse("2/7", "--shard").unwrap(),
            Shard { index: 2, count: 7 }
        );
        for bad in [
            "7/7",
            "1",
            "-1/3",
            "1.5/3",
            "a/b",
            "0/0",
            "0/1000001",
            "/3",
            "1/",
        ] {
            let e = Shard::parse(bad, "--shard").unwrap_err();
            assert_eq!(e.field(), "--shard", "{bad}");
            assert!(e.to_string().contains(&format!("(got `{bad}`)")), "{e}");
        }
    }

    #[test]
    fn the_hash_is_fnv1a_64() {
        // The FNV-1a reference values: the empty string is the offset basis, "a" 0xaf63dc4c8601ec8c.
        assert_eq!(document_hash(""), "cbf29ce484222325");
        assert_eq!(document_hash("a"), "af63dc4c8601ec8c");
    }
}
