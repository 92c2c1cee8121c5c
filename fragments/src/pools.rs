//! The two pools of the thesis' debris definition: un-eroded elements joined across unbroken
//! faces (§5.3.2.3), eroded elements grouped by erosion time and initial connectivity
//! (§5.3.2.2, eqs. 5.5–5.7).

use crate::ties::Tie;
use crate::union_find::UnionFind;

/// Connected components of the alive elements over unbroken faces, each a sorted element
/// list, ordered by their smallest element, and the number of broken faces between alive
/// elements.
pub fn uneroded(n: usize, alive: &[bool], ties: &[Tie]) -> (Vec<Vec<u32>>, usize) {
    let mut uf = UnionFind::new(n);
    let mut broken = 0;
    for c in ties {
        if alive[c.a as usize] && alive[c.b as usize] {
            if c.broken {
                broken += 1;
            } else {
                uf.union(c.a, c.b);
            }
        }
    }
    let members: Vec<u32> = (0..n as u32).filter(|&e| alive[e as usize]).collect();
    (
        components(&mut uf, &members, &mut vec![u32::MAX; n]),
        broken,
    )
}

/// Start times t_j^GE of the erosion windows (thesis eq. 5.7): t_1 the earliest erosion time,
/// t_j the earliest time later than t_{j−1} + Δt^GE. `times` must be sorted ascending.
pub fn window_starts(times: &[f64], dt: f64) -> Vec<f64> {
    let mut starts: Vec<f64> = Vec::new();
    for &t in times {
        match starts.last() {
            Some(&s) if t <= s + dt => {}
            _ => starts.push(t),
        }
    }
    starts
}

/// The eroded pool: elements with an erosion time, grouped into the windows of eq. 5.6
/// (G_j = {i : t_i − t_j^GE ≤ Δt^GE}, each element in the first window that takes it), then
/// split by initial connectivity (faces shared at t = 0). Returns each fragment's elements
/// with its window start, ordered by window then smallest element.
pub fn eroded(
    n: usize,
    erosion_time: &[Option<f64>],
    alive: &[bool],
    ties: &[Tie],
    dt: f64,
) -> Vec<(f64, Vec<u32>)> {
    let mut pool: Vec<(f64, u32)> = (0..n as u32)
        .filter(|&e| !alive[e as usize])
        .filter_map(|e| erosion_time[e as usize].map(|t| (t, e)))
        .collect();
    pool.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let times: Vec<f64> = pool.iter().map(|p| p.0).collect();
    let starts = window_starts(&times, dt);
    let mut window = vec![u32::MAX; n];
    let mut j = 0;
    for &(t, e) in &pool {
        while j + 1 < starts.len() && t >= starts[j + 1] {
            j += 1;
        }
        window[e as usize] = j as u32;
    }
    let mut uf = UnionFind::new(n);
    for c in ties {
        let (wa, wb) = (window[c.a as usize], window[c.b as usize]);
        if wa != u32::MAX && wa == wb {
            uf.union(c.a, c.b);
        }
    }
    // The windows are runs of the time-ordered pool.
    let mut out = Vec::new();
    let mut slot = vec![u32::MAX; n];
    let mut rest = &pool[..];
    for (j, &start) in starts.iter().enumerate() {
        let len = rest
            .iter()
            .position(|p| window[p.1 as usize] != j as u32)
            .unwrap_or(rest.len());
        let mut members: Vec<u32> = rest[..len].iter().map(|p| p.1).collect();
        members.sort_unstable();
        rest = &rest[len..];
        for comp in components(&mut uf, &members, &mut slot) {
            out.push((start, comp));
        }
    }
    out
}

/// Groups `members` (ascending) by their union–find root, in one pass: each group ascending,
/// the groups in the order of their smallest member. `slot` (one entry per element, all
/// `u32::MAX`) maps a root to its group while the pass runs and is left as it came.
fn components(uf: &mut UnionFind, members: &[u32], slot: &mut [u32]) -> Vec<Vec<u32>> {
    let mut groups: Vec<Vec<u32>> = Vec::new();
    let mut roots = Vec::new();
    for &e in members {
        let r = uf.find(e) as usize;
        match groups.get_mut(slot[r] as usize) {
            Some(g) => g.push(e),
            None => {
                slot[r] = groups.len() as u32;
                roots.push(r);
                groups.push(vec![e]);
            }
        }
    }
    for r in roots {
        slot[r] = u32::MAX;
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_follow_eq_5_7() {
        // Δt = 0.1: t1 = 0.0; 0.05, 0.1 in it; next start 0.15 (first > 0.1); 0.25 in it;
        // 0.26 > 0.25 starts the third.
        let t = [0.0, 0.05, 0.1, 0.15, 0.25, 0.26];
        assert_eq!(window_starts(&t, 0.1), vec![0.0, 0.15, 0.26]);
        assert_eq!(window_starts(&[], 0.1), Vec::<f64>::new());
    }

    fn chain(n: u32) -> Vec<Tie> {
        (0..n - 1)
            .map(|e| Tie {
                a: e,
                b: e + 1,
                broken: false,
            })
            .collect()
    }

    #[test]
    fn eroded_elements_split_by_window_and_by_connectivity() {
        // A chain 0-1-2-3-4; 0, 1 eroded at 1.0 and 1.05, 3 at 1.06, 4 at 2.0; 2 alive.
        let t = [Some(1.0), Some(1.05), None, Some(1.06), Some(2.0)];
        let alive = [false, false, true, false, false];
        let g = eroded(5, &t, &alive, &chain(5), 0.1);
        // Window 1 (1.0..1.1): {0, 1} connected, {3} apart (2 is not eroded); window 2: {4}.
        assert_eq!(g, vec![(1.0, vec![0, 1]), (1.0, vec![3]), (2.0, vec![4])]);
    }

    #[test]
    fn an_eroded_element_without_a_time_is_left_out() {
        let g = eroded(2, &[None, Some(0.5)], &[false, false], &chain(2), 0.1);
        assert_eq!(g, vec![(0.5, vec![1])]);
    }
}
