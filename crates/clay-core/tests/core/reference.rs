//! A plain, slow implementation of SPEC §2 written straight from the text,
//! block by block, with no shortcut: the oracle the fast core is compared to.

use clay_core::lattice::Lattice;
use clay_core::rule::{Params, Rule, block_hash};

/// Runs step `s` on a copy of the lattice; returns the new masses.
pub fn reference_step(lattice: &Lattice, p: &Params, s: u64) -> Vec<u32> {
    let d = lattice.dims();
    let [nx, ny, nz] = d.sides();
    let rank = d.rank();
    let o = (s % 2) as i64;
    let old = lattice.mass().to_vec();
    let mut new = old.clone();
    let origins = |n: usize| {
        let mut v = Vec::new();
        let mut a = -o;
        while a < n as i64 {
            v.push(a);
            a += 2;
        }
        v
    };
    let zs = if rank == 3 { origins(nz) } else { vec![0] };
    for &z0 in &zs {
        for &y0 in &origins(ny) {
            for &x0 in &origins(nx) {
                // (local index, linear index) of in-lattice cells, by local index.
                let mut cells: Vec<(usize, usize)> = Vec::new();
                let dzs = if rank == 3 { 2 } else { 1 };
                for dz in 0..dzs {
                    for dy in 0..2 {
                        for dx in 0..2 {
                            let (x, y, z) = (x0 + dx, y0 + dy, z0 + dz as i64);
                            if x < 0 || y < 0 || z < 0 || x >= nx as i64 || y >= ny as i64 || z >= nz as i64 {
                                continue;
                            }
                            let l = dx as usize + 2 * dy as usize + 4 * dz;
                            cells.push((l, d.index([x as usize, y as usize, z as usize])));
                        }
                    }
                }
                cells.sort();
                let key = cells.iter().map(|c| c.1).min().unwrap() as u64;
                let members: Vec<usize> = cells.iter().map(|c| c.1).filter(|&i| !lattice.is_obstacle(i)).collect();
                block(p, s, key, &members, &old, &mut new);
            }
        }
    }
    new
}

fn block(p: &Params, s: u64, key: u64, members: &[usize], old: &[u32], new: &mut [u32]) {
    let t = p.threshold as u64;
    let donors: Vec<usize> = members.iter().copied().filter(|&i| old[i] as u64 > t).collect();
    let acceptors: Vec<usize> = members.iter().copied().filter(|&i| old[i] as u64 <= t).collect();
    let (r, n) = (donors.len(), acceptors.len() as u64);
    if r == 0 || n == 0 {
        return;
    }
    let chosen = acceptors[(block_hash(p.seed, s, key) % n) as usize];
    let mut m: std::collections::HashMap<usize, u64> = members.iter().map(|&i| (i, old[i] as u64)).collect();
    match p.rule {
        Rule::Arata | Rule::Bingham => {
            let mut total = 0;
            for &i in &donors {
                let give = if p.rule == Rule::Arata { m[&i] * p.alpha.q16() as u64 / 65536 } else { m[&i] - t };
                *m.get_mut(&i).unwrap() -= give;
                total += give;
            }
            for &i in &acceptors {
                *m.get_mut(&i).unwrap() += total / n;
            }
            *m.get_mut(&chosen).unwrap() += total % n;
        }
        Rule::Sorted | Rule::Prorata => {
            let mut e: u64 = donors.iter().map(|i| m[i] - t).sum();
            let a: u64 = acceptors.iter().map(|i| t - m[i]).sum();
            for &i in &donors {
                m.insert(i, t);
            }
            if p.rule == Rule::Sorted {
                if e <= a {
                    let mut order: Vec<(u64, usize, usize)> =
                        acceptors.iter().map(|&i| (m[&i], members.iter().position(|&j| j == i).unwrap(), i)).collect();
                    order.sort();
                    for (_, _, i) in order {
                        let gain = (t - m[&i]).min(e);
                        *m.get_mut(&i).unwrap() += gain;
                        e -= gain;
                    }
                } else {
                    for &i in &acceptors {
                        m.insert(i, t + (e - a) / n);
                    }
                    *m.get_mut(&chosen).unwrap() += (e - a) % n;
                }
            } else {
                let mut sum = 0;
                for &i in &acceptors {
                    let g = (e * (t - m[&i])).checked_div(a).unwrap_or(e / n);
                    *m.get_mut(&i).unwrap() += g;
                    sum += g;
                }
                *m.get_mut(&chosen).unwrap() += e - sum;
            }
        }
    }
    for (i, v) in m {
        new[i] = u32::try_from(v).expect("cell mass fits u32");
    }
}
