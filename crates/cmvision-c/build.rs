//! Compiles the C baseline as CMVision would be: C99, `-O2`, no processor-specific flags (`cc`
//! passes the target's baseline, `-march=x86-64` on x86-64, as rustc assumes it too). Frame
//! pointers are left to `-O2` (omitted) rather than kept for the debug info the bench profile
//! asks for, as rustc leaves them.

fn main() {
    println!("cargo::rerun-if-changed=c/cmvision_like.c");
    println!("cargo::rerun-if-changed=c/cmvision_like.h");
    cc::Build::new()
        .file("c/cmvision_like.c")
        .include("c")
        .opt_level(2)
        .force_frame_pointer(false)
        .std("c99")
        .flag("-Wall")
        .flag("-Wextra")
        .warnings_into_errors(true)
        .compile("cmvision_like");
}
