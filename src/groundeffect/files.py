"""Files in and out, checked.

In: :func:`read_text_file` reads regular files only, at most a bounded number of bytes (a
symlink to ``/dev/zero``, a FIFO or a huge file is refused with one line, never read).

Out: :func:`check_output_path` refuses a place that cannot take the files (``/proc``, ``/sys``,
a path under a regular file, a name longer than the system allows, a folder without write
permission) before any work is done; :class:`OutputSet` writes the files of one command into a
private staging folder and renames them all into place, or leaves none (a failure on the last
file, a full disk); single files go through :func:`atomic_path` (temporary name, then
``os.replace``).
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import shutil
import stat
import tempfile
from pathlib import Path
from typing import Iterator

from groundeffect.errors import ConfigError, InputError, OutputError

#: Largest input file read [bytes]: 100 times the largest AVL deck or airfoil file we know
#: (a 12,000-point .dat is 0.3 MB); a configuration file is a few kB.
MAX_INPUT_BYTES = 8 * 2**20

#: Longest single name (path component) and whole path the system takes [bytes] (Linux).
NAME_MAX = 255
PATH_MAX = 4096

#: Folders that are no place for output files.
SYSTEM_FOLDERS = ("/proc", "/sys", "/dev")

#: Longest path quoted in a message [characters].
_SHOW = 80


def show_path(path) -> str:
    """``path`` for a message, cut to about 80 characters."""
    s = str(path)
    return s if len(s) <= _SHOW else f"{s[:_SHOW]}... ({len(s)} characters)"


def _check_name_lengths(p: Path, label: str, error=InputError) -> None:
    for part in p.parts:
        n = len(os.fsencode(part))
        if n > NAME_MAX:
            raise error(f"{label}: a name in the path has {n} bytes, more than the {NAME_MAX} "
                        "the file system allows; shorten it")
    n = len(os.fsencode(os.path.abspath(p)))
    if n > PATH_MAX:
        raise error(f"{label}: the path has {n} bytes, more than the {PATH_MAX} the system "
                    "allows; shorten it")


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "folder"), (stat.S_ISFIFO, "FIFO (named pipe)"),
                       (stat.S_ISCHR, "character device"), (stat.S_ISBLK, "block device"),
                       (stat.S_ISSOCK, "socket")):
        if test(mode):
            return name
    return "special file"


def is_regular_file(path) -> bool:
    """True if ``path`` names a regular file (following symlinks); False for anything else,
    including names the system refuses (too long, a loop)."""
    try:
        return stat.S_ISREG(os.stat(path).st_mode)
    except (OSError, ValueError):
        return False


def read_bytes_file(path, *, what: str, max_bytes: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of the regular file ``path`` (at most ``max_bytes``), or a
    :class:`ConfigError` naming ``what`` (e.g. "configuration file") and the fix."""
    p = Path(path)
    label = show_path(p)
    _check_name_lengths(p, label, ConfigError)
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise ConfigError(f"{label}: no such {what}; check the path") from None
    except OSError as exc:
        reason = {errno.ELOOP: "a symlink loop", errno.ENOTDIR: "a part of the path is a file",
                  errno.EACCES: "permission denied"}.get(exc.errno, exc.strerror or str(exc))
        raise ConfigError(f"{label}: cannot read the {what} ({reason}); check the path") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise ConfigError(f"{label}: is a {_kind(st.st_mode)}, not a regular file; give a "
                              f"{what}")
        if st.st_size > max_bytes:
            raise ConfigError(f"{label}: the {what} has {st.st_size} bytes, more than the "
                              f"{max_bytes} read; give a {what}, not a data dump")
        chunks, size = [], 0
        while size <= max_bytes:
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        raise ConfigError(f"{label}: cannot read the {what} ({exc.strerror or exc}); check "
                          "the path") from None
    finally:
        os.close(fd)
    data = b"".join(chunks)
    if len(data) > max_bytes:
        raise ConfigError(f"{label}: the {what} holds more than {max_bytes} bytes; give a {what}")
    return data


def read_text_file(path, *, what: str, max_bytes: int = MAX_INPUT_BYTES,
                   errors: str = "strict") -> str:
    """The UTF-8 text of the regular file ``path`` (see :func:`read_bytes_file`)."""
    data = read_bytes_file(path, what=what, max_bytes=max_bytes)
    try:
        return data.decode("utf-8", errors=errors)
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{show_path(path)}: not a UTF-8 text file ({exc.reason} at byte "
                          f"{exc.start}); give a {what}") from None


# ---------------------------------------------------------------------------------- output


def _nearest_existing(p: Path) -> Path:
    q = p
    while not q.exists() and not q.is_symlink() and q != q.parent:
        q = q.parent
    return q


def check_output_path(path, *, flag: str, folder: bool, suffixes: tuple[str, ...] = ()) -> Path:
    """Refuse an output path that cannot take the files, before any work; return it.

    ``folder``: the path is a folder the command writes into (created when written), else one
    file (``suffixes``: the allowed endings, e.g. ``(".png", ".svg")``). Refused: a name or
    path longer than the system allows, a place in /proc, /sys or /dev, a path under a
    regular file, an existing file where a folder is wanted (or the reverse), a folder without
    write permission. Nothing is created. Raises :class:`OutputError`.
    """
    p = Path(path)
    label = f"{flag} {show_path(p)}"
    if not str(p).strip():
        raise OutputError(f"{flag}: the path is empty; give a path")
    _check_name_lengths(p, label, OutputError)
    if suffixes and p.suffix.lower() not in suffixes:
        raise OutputError(f"{label}: the file must end in {', '.join(suffixes)}")
    try:
        real = Path(os.path.realpath(p))
    except (OSError, ValueError) as exc:
        raise OutputError(f"{label}: cannot resolve the path ({exc}); choose another") from None
    for sysdir in SYSTEM_FOLDERS:
        if real == Path(sysdir) or Path(sysdir) in real.parents:
            raise OutputError(f"{label}: {sysdir} is a system folder, not a place for output "
                              "files; choose a folder of your own")
    if p.exists():
        if folder and not p.is_dir():
            raise OutputError(f"{label}: is a file; give a folder")
        if not folder and p.is_dir():
            raise OutputError(f"{label}: is a folder; give a file name")
        if not folder and not is_regular_file(p):
            raise OutputError(f"{label}: is not a regular file; give a file name")
    holder = p if folder else (p.parent if str(p.parent) else Path("."))
    base = _nearest_existing(Path(os.path.abspath(holder)))
    if not base.is_dir():
        raise OutputError(f"{label}: {show_path(base)} is a file, so nothing can be written "
                          "under it; choose another path")
    if not os.access(base, os.W_OK | os.X_OK):
        raise OutputError(f"{label}: cannot write in {show_path(base)} (permission denied); "
                          "choose a folder you can write to")
    return p


def _os_failure(label: str, exc: OSError) -> OutputError:
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return OutputError(f"{label}: the disk is full ({exc.strerror}); nothing was written; "
                           "free some space or choose another folder")
    return OutputError(f"{label}: cannot write ({exc.strerror or exc}); nothing was written; "
                       "choose another place")


class OutputSet:
    """The files one command writes into ``folder``: all of them, or none.

    Use as a context manager; :meth:`path` gives the staging path of each file to write.
    On leaving without an exception the staged files are renamed into ``folder`` (created if
    missing), replacing earlier files of the same names; if any rename fails, the ones done
    are undone, replaced files are put back and a folder the set created is removed. On an
    exception (an ``OSError`` such as a full disk becomes :class:`OutputError`) nothing is
    left. ``written`` lists the final paths after a successful exit.
    """

    def __init__(self, folder, *, flag: str = "--out") -> None:
        self.folder = Path(folder)
        self.flag = flag
        self._names: list[str] = []
        self._stage: Path | None = None
        self.written: list[Path] = []

    @property
    def _label(self) -> str:
        return f"{self.flag} {show_path(self.folder)}"

    def __enter__(self) -> "OutputSet":
        check_output_path(self.folder, flag=self.flag, folder=True)
        base = _nearest_existing(Path(os.path.abspath(self.folder)))
        try:
            self._stage = Path(tempfile.mkdtemp(prefix=".groundeffect-stage-", dir=base))
        except OSError as exc:
            raise _os_failure(self._label, exc) from None
        return self

    def path(self, name: str) -> Path:
        """Where to write the file ``name`` (a plain file name) of the set."""
        if Path(name).name != name or name in ("", ".", ".."):
            raise ValueError(f"output name {name!r} must be a plain file name")
        if name not in self._names:
            self._names.append(name)
        return self._stage / name

    def figure(self, fig, stem: str, *, dpi: int = 150) -> None:
        """Add ``fig`` to the set as ``stem.png`` (``dpi``) and ``stem.svg``."""
        fig.savefig(self.path(f"{stem}.png"), dpi=dpi)
        fig.savefig(self.path(f"{stem}.svg"))

    def __exit__(self, exc_type, exc, tb) -> bool:
        try:
            if exc_type is None:
                self._commit()
        finally:
            shutil.rmtree(self._stage, ignore_errors=True)
        if exc_type is not None and issubclass(exc_type, OSError):
            raise _os_failure(self._label, exc) from None
        return False

    def _commit(self) -> None:
        for name in self._names:
            if not (self._stage / name).is_file():
                raise OutputError(f"{self._label}: {name} was not written")
            target = self.folder / name
            if target.is_dir() or (target.exists() and not is_regular_file(target)):
                raise OutputError(f"{self._label}: {show_path(target)} exists and is not a "
                                  "file; remove it or choose another folder")
        top = None  # the highest folder this set creates
        q = Path(os.path.abspath(self.folder))
        while not q.exists():
            top, q = q, q.parent
        moved: list[tuple[Path, Path]] = []
        done: list[Path] = []
        token = secrets.token_hex(4)
        try:
            self.folder.mkdir(parents=True, exist_ok=True)
            for name in self._names:
                target = self.folder / name
                if target.exists():
                    backup = self.folder / f".{name}.old-{token}"
                    os.replace(target, backup)
                    moved.append((target, backup))
                os.replace(self._stage / name, target)
                done.append(target)
        except OSError as exc:
            for t in done:
                with contextlib.suppress(OSError):
                    t.unlink()
            for t, b in moved:
                with contextlib.suppress(OSError):
                    os.replace(b, t)
            if top is not None:
                shutil.rmtree(top, ignore_errors=True)
            raise _os_failure(self._label, exc) from None
        for _, b in moved:
            with contextlib.suppress(OSError):
                b.unlink()
        self.written = done


@contextlib.contextmanager
def atomic_path(target: str | Path) -> Iterator[Path]:
    """Yield a temporary path in the target's folder; on success it replaces ``target``.

    On any exception the temporary file is removed and ``target`` is left untouched (an
    ``OSError``, e.g. a full disk, becomes :class:`OutputError`). The temporary name keeps the
    target's suffix so that writers that infer the format from it (matplotlib's ``savefig``)
    work.
    """
    target = Path(target)
    folder = target.parent if str(target.parent) else Path(".")
    label = show_path(target)
    if not folder.is_dir():
        raise OutputError(f"output folder {show_path(folder)} does not exist; create it or "
                          "choose another path")
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.stem[:40]}.", suffix=target.suffix[:20],
                                   dir=folder)
    except OSError as exc:
        raise OutputError(f"cannot write {label} ({exc.strerror or exc}); choose a folder you "
                          "can write to") from None
    os.close(fd)
    tmp_path = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    except BaseException as exc:
        with contextlib.suppress(FileNotFoundError):
            tmp_path.unlink()
        if isinstance(exc, OSError):
            raise _os_failure(label, exc) from None
        raise


def write_text(target: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``target`` atomically; return the target path."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return Path(target)


def write_bytes(target: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``target`` atomically; return the target path."""
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return Path(target)


def save_figure(fig, target: str | Path, **savefig_kwargs) -> Path:
    """Save a matplotlib figure atomically (format from the suffix: .png, .svg, .pdf)."""
    with atomic_path(target) as tmp:
        fig.savefig(tmp, **savefig_kwargs)
    return Path(target)
