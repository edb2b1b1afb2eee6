//! Writing output so that an error never panics nor leaves a half-written file behind:
//! each file is written to a temporary sibling, then renamed over the target. A target that
//! exists and is not a regular file (`/dev/null`, a pipe, a terminal) is written to directly:
//! renaming over it would replace the device with a file.

use std::fmt::Arguments;
use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

/// `println!` that returns an error when standard output cannot be written (a full disk, a
/// closed terminal) instead of panicking; for functions returning `anyhow::Result`.
macro_rules! say {
    () => {
        $crate::output::write_stdout(format_args!(""), true)?
    };
    ($($argument:tt)*) => {
        $crate::output::write_stdout(format_args!($($argument)*), true)?
    };
}
pub(crate) use say;

/// `print!` (no line end) that returns an error as [`say!`] does.
macro_rules! say_part {
    ($($argument:tt)*) => {
        $crate::output::write_stdout(format_args!($($argument)*), false)?
    };
}
pub(crate) use say_part;

/// Writes `text` to standard output, with a line end when `line`; an error names standard output.
pub fn write_stdout(text: Arguments, line: bool) -> Result<()> {
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_fmt(text)
        .and_then(|()| if line { stdout.write_all(b"\n") } else { Ok(()) })
        .context("cannot write to standard output")
}

/// Flushes standard output (at the end of a command), naming it in the error.
pub fn flush_stdout() -> Result<()> {
    std::io::stdout().flush().context("cannot write to standard output")
}

/// Checks before any work that `path` can be written: its folder exists, and it is not a folder
/// itself; `what` names the option in the message.
pub fn check_output_path(path: &Path, what: &str) -> Result<()> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        anyhow::bail!("{what} {}: the folder {} does not exist", path.display(), folder.display());
    }
    if path.is_dir() {
        anyhow::bail!("{what} {}: is a folder, not a file", path.display());
    }
    Ok(())
}

/// [`check_output_path`] for each output asked for, `(path, option)`, before any work, so that
/// a bad later path does not leave the earlier outputs behind.
pub fn check_output_paths(outputs: &[(Option<&Path>, &str)]) -> Result<()> {
    outputs
        .iter()
        .filter_map(|&(path, what)| path.map(|path| (path, what)))
        .try_for_each(|(path, what)| check_output_path(path, what))
}

/// Checks that `output` (given by the option `what`) is not the file `other` (given by `other_what`),
/// however the two are spelled: writing the one would overwrite the other.
pub fn check_distinct(output: &Path, what: &str, other: &Path, other_what: &str) -> Result<()> {
    let resolved = |path: &Path| path.canonicalize().or_else(|_| std::path::absolute(path)).ok();
    if resolved(output).is_some_and(|output| resolved(other) == Some(output)) {
        anyhow::bail!("{what} {}: is the same file as {other_what} {}", output.display(), other.display());
    }
    Ok(())
}

/// The picture formats of an output that only writes PNG, by their file name extensions.
pub const PNG_ONLY: &[&str] = &["png"];

/// The picture formats of a figure that can be drawn as PNG or SVG.
pub const PNG_OR_SVG: &[&str] = &["png", "svg"];

/// Checks before any work that the picture `path` (given by the option `what`) ends in one of
/// `extensions` (in any case): a picture is written in the format its name says, or not at all.
/// A device (`/dev/null`, a pipe) has no name to honour and takes the first format.
pub fn check_picture_path(path: &Path, what: &str, extensions: &[&str]) -> Result<()> {
    let extension = path.extension().and_then(|extension| extension.to_str()).unwrap_or_default();
    let is_device = std::fs::metadata(path).is_ok_and(|metadata| !metadata.is_file() && !metadata.is_dir());
    if is_device || extensions.iter().any(|wanted| extension.eq_ignore_ascii_case(wanted)) {
        return Ok(());
    }
    let formats: Vec<String> = extensions.iter().map(|wanted| wanted.to_uppercase()).collect();
    let names: Vec<String> = extensions.iter().map(|wanted| format!(".{wanted}")).collect();
    anyhow::bail!(
        "{what} {}: the picture is written as {}; give a name ending in {}",
        path.display(),
        formats.join(" or "),
        names.join(" or ")
    )
}

/// [`check_picture_path`] for each PNG picture asked for, `(path, option)`, before any work.
pub fn check_png_paths(outputs: &[(Option<&Path>, &str)]) -> Result<()> {
    outputs
        .iter()
        .filter_map(|&(path, what)| path.map(|path| (path, what)))
        .try_for_each(|(path, what)| check_picture_path(path, what, PNG_ONLY))
}

/// Writes `bytes` to `path` atomically (temporary file in the same directory, then rename).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    if std::fs::metadata(path).is_ok_and(|metadata| !metadata.is_file() && !metadata.is_dir()) {
        return std::fs::write(path, bytes).with_context(|| format!("{}: cannot write", path.display()));
    }
    let file_name = path.file_name().with_context(|| format!("{}: not a file path", path.display()))?;
    let mut temporary_name = std::ffi::OsString::from(".");
    temporary_name.push(file_name);
    temporary_name.push(format!(".{}.tmp", std::process::id()));
    let temporary = path.with_file_name(temporary_name);
    std::fs::write(&temporary, bytes).with_context(|| format!("{}: cannot write", path.display()))?;
    std::fs::rename(&temporary, path).map_err(|error| {
        let _ = std::fs::remove_file(&temporary);
        anyhow::Error::new(error).context(format!("{}: cannot write", path.display()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_the_whole_file_and_leaves_no_temporary() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("out.json");
        write_atomically(&target, b"{}").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"{}");
        assert_eq!(std::fs::read_dir(directory.path()).unwrap().count(), 1);
    }

    #[cfg(unix)]
    #[test]
    fn a_device_stays_a_device() {
        use std::os::unix::fs::FileTypeExt;
        let null = Path::new("/dev/null");
        write_atomically(null, b"discarded").unwrap();
        assert!(std::fs::metadata(null).unwrap().file_type().is_char_device(), "/dev/null was replaced");
    }

    #[test]
    fn output_paths_are_checked_before_the_work() {
        let directory = tempfile::tempdir().unwrap();
        assert!(check_output_path(&directory.path().join("out.json"), "-o").is_ok());
        assert!(check_output_path(Path::new("out.json"), "-o").is_ok());
        let message = check_output_path(&directory.path().join("missing/out.json"), "--plot").unwrap_err().to_string();
        assert!(message.starts_with("--plot ") && message.contains("does not exist"), "{message}");
        assert!(check_output_path(directory.path(), "-o").unwrap_err().to_string().contains("folder"));
        let replay = directory.path().join("match.replay");
        std::fs::write(&replay, b"").unwrap();
        let spelled_otherwise = directory.path().join(".").join("match.replay");
        let message = check_distinct(&spelled_otherwise, "-o", &replay, "the replay").unwrap_err().to_string();
        assert!(message.starts_with("-o ") && message.contains("same file as the replay"), "{message}");
        assert!(check_distinct(Path::new("page.html"), "--html", Path::new("./match.replay"), "-o").is_ok());
        assert!(check_distinct(Path::new("page.html"), "--html", Path::new("./page.html"), "-o").is_err());
        assert!(check_picture_path(Path::new("a.PNG"), "-o", PNG_ONLY).is_ok());
        assert!(check_picture_path(Path::new("png"), "-o", PNG_ONLY).is_err());
        assert!(check_picture_path(Path::new("/dev/null"), "-o", PNG_ONLY).is_ok());
        let message = check_picture_path(Path::new("r.bmp"), "-o", PNG_OR_SVG).unwrap_err().to_string();
        assert_eq!(message, "-o r.bmp: the picture is written as PNG or SVG; give a name ending in .png or .svg");
    }

    #[test]
    fn a_missing_directory_is_an_error_naming_the_file() {
        let directory = tempfile::tempdir().unwrap();
        let target = directory.path().join("missing").join("out.json");
        let message = format!("{:#}", write_atomically(&target, b"x").unwrap_err());
        assert!(message.contains("out.json"), "{message}");
    }
}
