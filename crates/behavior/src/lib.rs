//! The CMPack'02 team play (report section 4). So far: the supporters' positioning by potential
//! fields (section 4.3).

pub mod potential_fields;
