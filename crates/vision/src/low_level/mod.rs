//! The low-level pipeline, one file a stage, in the order a frame goes through them: the
//! [`threshold_table`] and [`color_classes`] it is given, [`classify`] (the colour map),
//! [`encode_and_connect`] (runs joined by union-find), [`region`] (region sums and chains), [`sort`]
//! (per-colour lists, largest first) and [`merge`] (density merging), run in turn by the
//! [`segmenter`]. [`instruction_set`] decides once which kernels run; the machine-specific ones
//! are under `x86`, each taking the token that proves its instructions are there.

pub(crate) mod cell_index;
pub mod classify;
pub mod color_classes;
pub mod encode_and_connect;
pub mod extract_regions;
pub(crate) mod flat_marks;
pub mod instruction_set;
pub mod merge;
pub(crate) mod merge_passes;
pub(crate) mod merge_reach;
pub mod region;
pub(crate) mod row_masks;
pub mod runs;
pub(crate) mod segment_loop;
pub mod segmenter;
pub mod sort;
pub(crate) mod table_lookup;
#[cfg(test)]
pub(crate) mod test_bytes;
pub mod threshold_table;
pub(crate) mod union_find;
#[cfg(target_arch = "x86_64")]
pub(crate) mod x86;
