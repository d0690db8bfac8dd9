"""Output files are written whole or not at all: into a temporary beside the target, then
renamed over it (mode 0644). Shared by the scripts in this folder."""
import os
import tempfile


def write_atomically(path, write, binary=True):
    """Calls write(f) with a file open on a temporary in path's folder, then renames it to path."""
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=directory)
    try:
        with (os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", newline="")) as f:
            write(f)
        os.chmod(tmp, 0o644)  # mkstemp makes it 0600
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_png(fig, path, dpi):
    write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=dpi))
