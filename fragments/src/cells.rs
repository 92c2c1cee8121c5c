//! The coincidence sites of [`crate::ties::sites`] from each node's primary cell and, for
//! near-boundary nodes, its shifted cell, in node chunks that run in parallel.
//!
//! Each chunk keeps, in node order, a table of its primary cells (the first node of the chunk
//! in each) and of its shifted cells (the first site met in each, as the chunk's first node of
//! that site's cell). A cell's first node over the whole model is its first node in the
//! earliest chunk that holds the cell, found by read-only look-ups in the earlier chunks'
//! tables; two sites meeting in a shifted cell, within a chunk or across chunks, are joined by
//! a union–find (built only when such a pair holds two different sites). The site of a node —
//! the smallest node of its primary cell, then the smallest site of its joined group — is a
//! property of the coordinates alone, so the result is the same for any number of chunks and
//! threads.

use crate::union_find::UnionFind;
use foldhash::fast::FixedState;
use rayon::prelude::*;
use std::collections::HashMap;
use std::hash::Hash;

/// Smallest chunk worth a task of its own \[nodes\].
const MIN_CHUNK: usize = 1 << 15;

/// Nodes whose cells are computed together before they are looked up.
const BLOCK: usize = 2048;

type Table<K, V> = HashMap<K, V, FixedState>;

fn table<K, V>(capacity: usize) -> Table<K, V> {
    HashMap::with_capacity_and_hasher(capacity, FixedState::with_seed(0))
}

/// One chunk's cells.
struct Part<K> {
    /// Primary cell → the chunk's first node in it and that node's shift code.
    primary: Table<K, (u32, u8)>,
    /// Shifted cell → the chunk's first node of the primary cell of the first node met in it.
    shifted: Table<K, u32>,
    /// Pairs of such first nodes that met in a shifted cell.
    pairs: Vec<(u32, u32)>,
}

/// One chunk per thread, at most 8 (chunk c looks its first nodes up in the c tables before
/// it), each of at least [`MIN_CHUNK`] nodes.
pub fn chunks(nodes: usize) -> usize {
    rayon::current_num_threads()
        .min(8)
        .min(nodes / MIN_CHUNK)
        .max(1)
}

/// Sites from `cells(p) = (k, code)`: the primary cell `k` of node p and its shift code, 0 if
/// p lies far from the cell boundaries, else one that gives the shifted cell `shift(k, code)`
/// (different codes ≠ 0 give different shifted cells). The nodes are scanned in `chunks`
/// chunks of equal size (the last one shorter).
pub fn join<K: Copy + Eq + Hash + Send + Sync>(
    x: &[[f64; 3]],
    chunks: usize,
    cells: impl Fn(&[f64; 3]) -> (K, u8) + Sync,
    shift: impl Fn(K, u8) -> K + Sync,
) -> Vec<u32> {
    let n = x.len();
    let size = n.div_ceil(chunks.max(1)).max(1);
    let mut site = vec![0u32; n];
    let parts: Vec<Part<K>> = site
        .par_chunks_mut(size)
        .zip(x.par_chunks(size))
        .enumerate()
        .map(|(c, (s, xs))| scan(c * size, xs, s, &cells, &shift))
        .collect();
    // A chunk's first node of a cell held by an earlier chunk takes that chunk's first node,
    // and the other nodes follow their chunk's first node (which precedes them).
    let across: Vec<Vec<(u32, u32)>> = site
        .par_chunks_mut(size)
        .enumerate()
        .skip(1)
        .map(|(c, s)| {
            let base = c * size;
            let (earlier, part) = (&parts[..c], &parts[c]);
            for (k, &(l, _)) in &part.primary {
                if let Some(&(g, _)) = earlier.iter().find_map(|e| e.primary.get(k)) {
                    s[l as usize - base] = g;
                }
            }
            for (j, i) in (base..base + s.len()).enumerate() {
                let l = s[j] as usize;
                if l >= base && l != i {
                    s[j] = s[l - base];
                }
            }
            part.shifted
                .iter()
                .filter_map(|(k, &r)| {
                    earlier
                        .iter()
                        .find_map(|e| e.shifted.get(k))
                        .map(|&r0| (r0, r))
                })
                .collect()
        })
        .collect();
    let joins: Vec<(u32, u32)> = parts
        .iter()
        .flat_map(|p| &p.pairs)
        .chain(across.iter().flatten())
        .map(|&(a, b)| (site[a as usize], site[b as usize]))
        .filter(|(a, b)| a != b)
        .collect();
    if joins.is_empty() {
        return site;
    }
    let mut uf = UnionFind::new(n);
    for (a, b) in joins {
        uf.union(a, b);
    }
    let mut smallest = vec![u32::MAX; n];
    for i in 0..n as u32 {
        let r = uf.find(i) as usize;
        smallest[r] = smallest[r].min(i);
    }
    for s in site.iter_mut() {
        *s = smallest[uf.find(*s) as usize];
    }
    site
}

/// One chunk in node order: `s[j]` becomes the chunk's first node in node `base + j`'s
/// primary cell. A node adds its shifted cell when it is the first of its primary cell or its
/// shift code differs from that first node's (a copy identical to the bit never does); the
/// shifted cells are entered after the scan, in node order.
fn scan<K: Copy + Eq + Hash>(
    base: usize,
    x: &[[f64; 3]],
    s: &mut [u32],
    cells: &impl Fn(&[f64; 3]) -> (K, u8),
    shift: &impl Fn(K, u8) -> K,
) -> Part<K> {
    // Sized for a mesh of 8-node elements on their own nodes (8 copies per site, and the
    // sites on the chunk's faces: 1/64 more, so that a block of 30 layers or more does not
    // rehash near its end); grows when there are more sites.
    let mut primary: Table<K, (u32, u8)> = table(x.len() / 8 + x.len() / 64);
    let mut links: Vec<(K, u32)> = Vec::with_capacity(x.len() / 8);
    // The cells of a block are computed before its look-ups, which then overlap in memory.
    let mut block: Vec<(K, u8)> = Vec::with_capacity(BLOCK);
    for (b, (xb, sb)) in x.chunks(BLOCK).zip(s.chunks_mut(BLOCK)).enumerate() {
        block.clear();
        block.extend(xb.iter().map(cells));
        for (j, (&(k, code), sj)) in block.iter().zip(sb.iter_mut()).enumerate() {
            let i = (base + b * BLOCK + j) as u32;
            let &mut (first, fc) = primary.entry(k).or_insert((i, code));
            *sj = first;
            if code != 0 && (first == i || code != fc) {
                links.push((shift(k, code), first));
            }
        }
    }
    let mut shifted: Table<K, u32> = table(links.len());
    let mut pairs = Vec::new();
    for (k, first) in links {
        let r = *shifted.entry(k).or_insert(first);
        if r != first {
            pairs.push((r, first));
        }
    }
    Part {
        primary,
        shifted,
        pairs,
    }
}
