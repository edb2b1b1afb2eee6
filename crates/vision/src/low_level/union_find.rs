//! Union-find over runs: a region is a tree in the runs' `parent` fields, every parent before its
//! child, and a root its own parent.

use crate::low_level::runs::Run;

/// Joins the trees holding runs `a` and `b`; the smaller root becomes the parent of the larger, which
/// keeps every parent index below its child's.
pub(crate) fn union(runs: &mut [Run], a: u32, b: u32) -> u32 {
    let (root_a, root_b) = (find_root(runs, a), find_root(runs, b));
    let (root, child) = if root_a < root_b { (root_a, root_b) } else { (root_b, root_a) };
    runs[child as usize].parent = root;
    root
}

/// The root of `index`'s tree, halving the path on the way (each visited run skips to its grandparent).
fn find_root(runs: &mut [Run], mut index: u32) -> u32 {
    loop {
        let parent = runs[index as usize].parent;
        if parent == index {
            return index;
        }
        let grandparent = runs[parent as usize].parent;
        runs[index as usize].parent = grandparent;
        index = grandparent;
    }
}
