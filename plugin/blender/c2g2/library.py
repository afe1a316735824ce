"""Where libc2g2 and the model pack come from: the add-on preference, then the environment
($C2G2_LIBRARY, $C2G2_MODEL), then the build tree this add-on was made from (build_tree.json in the zip)."""
import json
import os

from . import binding

_BUILD_TREE_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "build_tree.json")
_models = {}


def _build_tree():
    try:
        with open(_BUILD_TREE_FILE, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def _first(preference, variable, key):
    """(path, where it came from) of the first place that names one, or (None, None)."""
    for path, source in ((preference, "the add-on preference"), (os.environ.get(variable), "$" + variable),
                         (_build_tree().get(key), "the build tree")):
        if path:
            return os.path.abspath(os.path.expanduser(path)), source
    return None, None


def load(preferences):
    """The binding with libc2g2 loaded (RuntimeError naming the path and where it came from)."""
    path, source = _first(preferences.library_path, "C2G2_LIBRARY", "library")
    if not path:
        raise RuntimeError("libc2g2 not found: set its path in the C2G2 add-on's preferences or in $C2G2_LIBRARY")
    try:
        binding.load_library(path)
    except OSError as e:
        raise RuntimeError("libc2g2 from %s: %s" % (source, e)) from None
    return binding


def model(preferences):
    """The model pack (loaded once per path)."""
    load(preferences)
    path, source = _first(preferences.model_path, "C2G2_MODEL", "model")
    if not path:
        raise RuntimeError("no model pack: set its folder in the C2G2 add-on's preferences or in $C2G2_MODEL")
    if path not in _models:
        try:
            _models[path] = binding.Model.load(path)
        except binding.C2g2Error as e:
            raise RuntimeError("model pack from %s: %s" % (source, e)) from None
    return _models[path]
