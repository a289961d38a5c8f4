//! The files `tristim` writes (`image convert`'s OUT, `render`'s `-o`,
//! `--spectral-exr` and `--preview`, `plot ... -o`), all by one rule:
//!
//! - A regular file, or a name that does not exist yet, is written whole to
//!   `.NAME.tmp-PID` beside it, flushed to disk and renamed over `NAME`, so
//!   that `NAME` is never half-written. A file that is replaced keeps its
//!   permissions. On an error, a panic, or SIGINT, SIGTERM or SIGHUP (on
//!   Unix) the temporary file is removed.
//! - A symbolic link is never replaced: the file it points to is written,
//!   by the same temporary file and rename in that file's directory (as a
//!   shell's `>` writes through a link). A link to nothing is refused.
//! - A FIFO or a character device (a pipe, a terminal, `/dev/stdout`) is
//!   written through: opened write-only, neither created nor truncated nor
//!   replaced, when the whole output is ready (an OpenEXR file is made in
//!   memory first, since the format is written with seeks). Opening a FIFO
//!   waits for a reader, as a shell's `>` does.
//! - A directory, a block device (a disk) or a socket is refused.
//! - An output that is the same file as one of the command's inputs (the
//!   same device and inode, whatever the names; on other systems the same
//!   canonical path) is refused, as are two outputs that are one file.
//!
//! Each command checks that its outputs' names end in the extension of what
//! it writes.

use std::ffi::OsString;
use std::fs::{self, File};
use std::io::{Cursor, Seek, Write};
use std::path::{Path, PathBuf};

use crate::CliError;

/// A destination that can be written and sought (a file, or memory).
pub(crate) trait WriteSeek: Write + Seek {}

impl<T: Write + Seek> WriteSeek for T {}

/// One file's identity: its device and inode on Unix, its canonical path
/// elsewhere.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct FileId(#[cfg(unix)] (u64, u64), #[cfg(not(unix))] PathBuf);

/// The identity of the file `path` names (following symbolic links), or
/// `None` when there is none.
pub(crate) fn file_id(path: &Path) -> Option<FileId> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        fs::metadata(path).ok().map(|m| FileId((m.dev(), m.ino())))
    }
    #[cfg(not(unix))]
    {
        fs::canonicalize(path).ok().map(FileId)
    }
}

/// Whether `path`'s name ends in `.EXT` for one of `extensions`
/// (lowercase; compared case-insensitively).
pub(crate) fn has_extension(path: &Path, extensions: &[&str]) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| extensions.iter().any(|x| e.eq_ignore_ascii_case(x)))
}

/// Where an output's bytes go.
#[derive(Debug)]
enum Target {
    /// A regular file or a new one: `temp` beside `file`, renamed over it.
    File {
        /// The file replaced: the named one, or the one a link names.
        file: PathBuf,
        /// The temporary file beside it.
        temp: PathBuf,
    },
    /// A FIFO or character device, written through.
    Stream,
}

/// One output file of a command, checked before the command's work.
#[derive(Debug)]
pub(crate) struct Output {
    /// The path as the user gave it.
    path: PathBuf,
    /// The option or argument that named it, for messages (`-o`, `OUT`).
    flag: String,
    target: Target,
}

impl Output {
    /// Checks the destination `path` named by `flag` (see the module docs
    /// for what is written how and what is refused) and names its
    /// temporary file. Nothing is created yet.
    pub(crate) fn new(path: &Path, flag: &str) -> Result<Output, CliError> {
        let shown = path.display();
        let usage = |why: String| CliError::Usage(format!("{flag} {shown}: {why}"));
        let (file, meta) = match fs::symlink_metadata(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => (path.to_path_buf(), None),
            Err(e) => {
                return Err(CliError::Data(format!(
                    "{flag} {shown}: cannot examine it: {e}"
                )));
            }
            Ok(m) if m.file_type().is_symlink() => match fs::metadata(path) {
                Ok(target) => {
                    let resolved = fs::canonicalize(path).map_err(|e| {
                        CliError::Data(format!("{flag} {shown}: cannot resolve the link: {e}"))
                    })?;
                    (resolved, Some(target))
                }
                Err(_) => {
                    let to = fs::read_link(path)
                        .map(|t| t.display().to_string())
                        .unwrap_or_else(|_| "?".into());
                    return Err(usage(format!(
                        "a symbolic link to {to}, which does not exist; tristim writes through \
                         a link but does not create its target: name a file"
                    )));
                }
            },
            Ok(m) => (path.to_path_buf(), Some(m)),
        };
        if let Some(m) = &meta {
            let t = m.file_type();
            if t.is_dir() {
                return Err(CliError::Usage(format!(
                    "output {shown} is a directory; name a file (for {flag})"
                )));
            }
            if !t.is_file() {
                return match special_kind(&t) {
                    Special::Stream => Ok(Output {
                        path: path.to_path_buf(),
                        flag: flag.to_string(),
                        target: Target::Stream,
                    }),
                    Special::Refused(what) => Err(usage(format!(
                        "{what}; tristim writes regular files, FIFOs and character devices only: \
                         name a file"
                    ))),
                };
            }
        }
        let name = file
            .file_name()
            .ok_or_else(|| usage("not a file name".into()))?;
        let dir = match file.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !dir.is_dir() {
            return Err(CliError::Usage(format!(
                "output directory {} does not exist (for {flag} {shown})",
                dir.display(),
            )));
        }
        let mut temp_name = OsString::from(".");
        temp_name.push(name);
        temp_name.push(format!(".tmp-{}", std::process::id()));
        let temp = dir.join(temp_name);
        Ok(Output {
            path: path.to_path_buf(),
            flag: flag.to_string(),
            target: Target::File { file, temp },
        })
    }

    /// The path as the user gave it.
    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    /// The option or argument that named this output.
    pub(crate) fn flag(&self) -> &str {
        &self.flag
    }

    /// The identity of the file this output would write, if it exists.
    pub(crate) fn id(&self) -> Option<FileId> {
        file_id(&self.path)
    }

    /// An error writing this output: exit 1, naming it (and the temporary
    /// file, if any).
    pub(crate) fn write_error(&self, e: impl std::fmt::Display) -> CliError {
        match &self.target {
            Target::File { temp, .. } => CliError::Data(format!(
                "cannot write {} (temporary file {}): {e}",
                self.path.display(),
                temp.display()
            )),
            Target::Stream => CliError::Data(format!("cannot write {}: {e}", self.path.display())),
        }
    }

    /// Makes the output with `write` (to the temporary file, flushed to
    /// disk, or to memory for a FIFO or device); the returned [`Staged`]
    /// puts it in place when committed and removes the temporary file when
    /// dropped uncommitted (so several outputs can be made first and put in
    /// place together). On any error the temporary file is removed.
    pub(crate) fn stage(
        &self,
        write: impl FnOnce(&mut dyn WriteSeek) -> Result<(), CliError>,
    ) -> Result<Staged<'_>, CliError> {
        match &self.target {
            Target::File { file, temp } => {
                // Registered first, so that no signal finds the file made
                // but not yet registered (the name is this process's own).
                let slot = cleanup::register(temp);
                let mut out = match File::create_new(temp) {
                    Ok(f) => f,
                    Err(e) => {
                        if let Some(slot) = slot {
                            cleanup::unregister(slot);
                        }
                        return Err(self.write_error(e));
                    }
                };
                let staged = Staged {
                    output: self,
                    pending: Pending::Temp(slot),
                };
                if let Ok(old) = fs::metadata(file) {
                    out.set_permissions(old.permissions())
                        .map_err(|e| self.write_error(e))?;
                }
                write(&mut out)?;
                out.sync_all().map_err(|e| self.write_error(e))?;
                Ok(staged)
            }
            Target::Stream => {
                let mut bytes = Cursor::new(Vec::new());
                write(&mut bytes)?;
                Ok(Staged {
                    output: self,
                    pending: Pending::Bytes(bytes.into_inner()),
                })
            }
        }
    }

    /// Makes the output from the OpenEXR `image` (see [`Output::stage`]),
    /// reporting the fraction written to `on_progress`.
    pub(crate) fn stage_exr(
        &self,
        image: &exr::image::AnyImage,
        on_progress: impl FnMut(f64),
    ) -> Result<Staged<'_>, CliError> {
        use exr::image::write::WritableImage;
        self.stage(|w| {
            image
                .write()
                .on_progress(on_progress)
                .to_unbuffered(w)
                .map_err(|e| match e {
                    exr::error::Error::Io(e) => self.write_error(e),
                    e => self.write_error(e),
                })
        })
    }

    /// Makes the output from `bytes` (see [`Output::stage`]).
    pub(crate) fn stage_bytes(&self, bytes: &[u8]) -> Result<Staged<'_>, CliError> {
        self.stage(|w| w.write_all(bytes).map_err(|e| self.write_error(e)))
    }

    /// Refuses this output when it is the same file as `input`, which
    /// `what` describes in the error (`IN box.exr`, `the scene s.xml`,
    /// `meshes/box.obj, which the scene loads`).
    pub(crate) fn refuse_input(&self, input: &Path, what: &str) -> Result<(), CliError> {
        match (self.id(), file_id(input)) {
            (Some(out), Some(inp)) if out == inp => Err(CliError::Usage(format!(
                "{} {} is the same file as {what}; writing it would destroy an input of the \
                 command: name another file",
                self.flag,
                self.path.display()
            ))),
            _ => Ok(()),
        }
    }
}

/// What a file that is neither regular nor a directory is to an output.
enum Special {
    /// Written through.
    Stream,
    /// Refused, with what it is.
    Refused(&'static str),
}

#[cfg(unix)]
fn special_kind(t: &fs::FileType) -> Special {
    use std::os::unix::fs::FileTypeExt;
    if t.is_fifo() || t.is_char_device() {
        Special::Stream
    } else if t.is_block_device() {
        Special::Refused("a block device (a disk)")
    } else if t.is_socket() {
        Special::Refused("a socket")
    } else {
        Special::Refused("not a regular file")
    }
}

#[cfg(not(unix))]
fn special_kind(_: &fs::FileType) -> Special {
    Special::Refused("not a regular file")
}

/// An error when two of `outputs` are one file (by name, or by identity
/// through a link).
pub(crate) fn distinct(outputs: &[&Output], flags: &str) -> Result<(), CliError> {
    let key = |o: &Output| std::path::absolute(o.path()).unwrap_or_else(|_| o.path().to_path_buf());
    for (i, a) in outputs.iter().enumerate() {
        for b in &outputs[..i] {
            let same_id = matches!((a.id(), b.id()), (Some(x), Some(y)) if x == y);
            if key(a) == key(b) || same_id {
                return Err(CliError::Usage(format!(
                    "{} is named for two outputs ({flags}); give each its own file",
                    key(a).display()
                )));
            }
        }
    }
    Ok(())
}

/// What a [`Staged`] output still has to do.
enum Pending {
    /// Rename the temporary file (registered for removal on a signal in
    /// that slot, if one was free).
    Temp(Option<usize>),
    /// Write these bytes through to the FIFO or device.
    Bytes(Vec<u8>),
    /// Nothing.
    Done,
}

/// A complete output waiting to be put in place; its temporary file is
/// removed when dropped uncommitted (on an error or a panic).
pub(crate) struct Staged<'a> {
    output: &'a Output,
    pending: Pending,
}

impl Staged<'_> {
    /// Renames the temporary file over the destination (after checking it
    /// is still a regular file or nothing), or writes the bytes through to
    /// the FIFO or device.
    pub(crate) fn commit(mut self) -> Result<(), CliError> {
        let output = self.output;
        match std::mem::replace(&mut self.pending, Pending::Done) {
            Pending::Temp(slot) => {
                let Target::File { file, temp } = &output.target else {
                    unreachable!("a temporary file is staged for a file target only");
                };
                // Put back so that drop removes the file on an error.
                self.pending = Pending::Temp(slot);
                if let Ok(m) = fs::symlink_metadata(file)
                    && !m.file_type().is_file()
                {
                    return Err(output.write_error(format!(
                        "{} is no longer a regular file; it is left as it is",
                        file.display()
                    )));
                }
                fs::rename(temp, file).map_err(|e| output.write_error(e))?;
                self.pending = Pending::Done;
                if let Some(slot) = slot {
                    cleanup::unregister(slot);
                }
                Ok(())
            }
            Pending::Bytes(bytes) => {
                let mut out = fs::OpenOptions::new()
                    .write(true)
                    .open(&output.path)
                    .map_err(|e| output.write_error(e))?;
                // Replaced by a regular file since the check: writing
                // without truncating would leave a mix of old and new.
                if out.metadata().is_ok_and(|m| m.is_file()) {
                    return Err(output.write_error(
                        "it is no longer a FIFO or device but a regular file; it is left as it is",
                    ));
                }
                out.write_all(&bytes)
                    .and_then(|()| out.flush())
                    .map_err(|e| output.write_error(e))
            }
            Pending::Done => Ok(()),
        }
    }
}

impl Drop for Staged<'_> {
    fn drop(&mut self) {
        if let (Pending::Temp(slot), Target::File { temp, .. }) =
            (&self.pending, &self.output.target)
        {
            let _ = fs::remove_file(temp);
            if let Some(slot) = slot {
                cleanup::unregister(*slot);
            }
        }
    }
}

/// Removing temporary files when the process is interrupted: a handler of
/// SIGINT, SIGTERM and SIGHUP (installed when the first temporary file is
/// made, and not over a signal the process was started ignoring) unlinks
/// every registered file, then lets the signal end the process as it would
/// have (the handler is reset to the default and the signal raised again).
/// The paths are kept as C strings in atomic pointers, which the handler
/// reads without locking or allocating; a path is never freed, since the
/// handler may be reading it (a handful of short strings per run).
#[cfg(unix)]
mod cleanup {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    use std::path::Path;
    use std::ptr::null_mut;
    use std::sync::Once;
    use std::sync::atomic::{AtomicPtr, Ordering};

    /// Temporary files that can be registered at once (a render has three
    /// outputs).
    const SLOTS: usize = 8;

    static PATHS: [AtomicPtr<libc::c_char>; SLOTS] = [const { AtomicPtr::new(null_mut()) }; SLOTS];

    static INSTALL: Once = Once::new();

    extern "C" fn on_signal(signal: libc::c_int) {
        for slot in &PATHS {
            let path = slot.load(Ordering::SeqCst);
            if !path.is_null() {
                // SAFETY: a registered pointer is a leaked, NUL-terminated
                // CString that is never freed; unlink is async-signal-safe.
                unsafe {
                    libc::unlink(path);
                }
            }
        }
        // SAFETY: SA_RESETHAND restored the default action on entry; the
        // signal is blocked until this handler returns, then ends the
        // process as it would have without the handler.
        unsafe {
            libc::raise(signal);
        }
    }

    fn install() {
        INSTALL.call_once(|| {
            for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                // SAFETY: plain sigaction calls with zeroed, then filled
                // structures; the handler only calls async-signal-safe
                // functions.
                unsafe {
                    let mut old: libc::sigaction = std::mem::zeroed();
                    if libc::sigaction(signal, std::ptr::null(), &mut old) != 0
                        || old.sa_sigaction == libc::SIG_IGN
                    {
                        continue;
                    }
                    let mut action: libc::sigaction = std::mem::zeroed();
                    action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as usize;
                    action.sa_flags = libc::SA_RESETHAND;
                    libc::sigemptyset(&mut action.sa_mask);
                    libc::sigaction(signal, &action, null_mut());
                }
            }
        });
    }

    /// Registers `path` for removal on a signal; the slot, or `None` when
    /// none is free (then the file is removed on errors only).
    pub(super) fn register(path: &Path) -> Option<usize> {
        install();
        let c = CString::new(path.as_os_str().as_bytes()).ok()?;
        let raw = c.into_raw();
        for (i, slot) in PATHS.iter().enumerate() {
            if slot
                .compare_exchange(null_mut(), raw, Ordering::SeqCst, Ordering::SeqCst)
                .is_ok()
            {
                return Some(i);
            }
        }
        // SAFETY: `raw` came from into_raw above and was never shared.
        drop(unsafe { CString::from_raw(raw) });
        None
    }

    /// Forgets the file in `slot` (renamed or removed). Its string is
    /// leaked: the handler may be reading it.
    pub(super) fn unregister(slot: usize) {
        PATHS[slot].store(null_mut(), Ordering::SeqCst);
    }
}

/// Elsewhere temporary files are removed on errors and panics only.
#[cfg(not(unix))]
mod cleanup {
    use std::path::Path;

    pub(super) fn register(_: &Path) -> Option<usize> {
        None
    }

    pub(super) fn unregister(_: usize) {}
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_staged_file_dropped_uncommitted_is_removed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.exr");
        let out = Output::new(&path, "-o").unwrap();
        let staged = out.stage_bytes(b"abc").unwrap();
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
        drop(staged);
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    #[test]
    fn a_destination_that_became_a_directory_is_left_and_the_temporary_file_removed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.exr");
        let out = Output::new(&path, "-o").unwrap();
        fs::create_dir(&path).unwrap();
        fs::write(path.join("keep.txt"), "mine").unwrap();
        let err = out.stage_bytes(b"abc").unwrap().commit().unwrap_err();
        assert!(
            err.to_string().contains("no longer a regular file"),
            "{err}"
        );
        let left: Vec<_> = fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(left.len(), 1);
        assert_eq!(fs::read_to_string(path.join("keep.txt")).unwrap(), "mine");
    }

    #[test]
    fn a_replaced_file_keeps_its_permissions() {
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("a.svg");
            fs::write(&path, "old").unwrap();
            fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
            let out = Output::new(&path, "-o").unwrap();
            out.stage_bytes(b"new").unwrap().commit().unwrap();
            assert_eq!(fs::read_to_string(&path).unwrap(), "new");
            let mode = fs::metadata(&path).unwrap().permissions().mode() & 0o777;
            assert_eq!(mode, 0o640);
        }
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_that_became_a_regular_file_is_not_overwritten() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f.exr");
        let made = std::process::Command::new("mkfifo").arg(&path).status();
        assert!(made.unwrap().success());
        let out = Output::new(&path, "-o").unwrap();
        fs::remove_file(&path).unwrap();
        fs::write(&path, "someone else's file").unwrap();
        let err = out.stage_bytes(b"abc").unwrap().commit().unwrap_err();
        assert!(err.to_string().contains("no longer a FIFO"), "{err}");
        assert_eq!(fs::read_to_string(&path).unwrap(), "someone else's file");
    }

    #[test]
    fn extensions_compare_without_case() {
        assert!(has_extension(Path::new("a.EXR"), &["exr"]));
        assert!(has_extension(Path::new("d/a.png"), &["svg", "png"]));
        assert!(!has_extension(Path::new("a.exr.png"), &["exr"]));
        assert!(!has_extension(Path::new("exr"), &["exr"]));
    }
}
