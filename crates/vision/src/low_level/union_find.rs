//! Union-find over runs: a region is a tree in the runs' `parent` fields, every parent before its
//! child, and a root its own parent.

use crate::low_level::runs::{NO_RUN, Run};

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

/// For extraction, which takes the runs in order: the root of run `index`, whose parent comes
/// earlier (or is the run itself) and has its root as its parent by then, so the root is one load
/// away; `None` for a background run, whose chain is ended here (it is in no region).
#[inline(always)]
pub(crate) fn root_in_order(runs: &mut [Run], index: usize) -> Option<u32> {
    let run = runs[index];
    if run.color == 0 {
        runs[index].next = NO_RUN;
        return None;
    }
    Some(runs[run.parent as usize].parent)
}
