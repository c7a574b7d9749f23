"""Files written whole or not at all: a temporary file in the same folder, renamed over the target."""
import os
import tempfile


def write_atomically(path, text):
    """Writes `text` to `path` through a temporary file beside it; on any failure nothing is left."""
    folder, name = os.path.split(os.path.abspath(path))
    handle, partial = tempfile.mkstemp(prefix=name + ".", suffix=".partial", dir=folder)
    try:
        with os.fdopen(handle, "w") as file:
            file.write(text)
        os.replace(partial, path)
    except BaseException:
        os.unlink(partial)
        raise
