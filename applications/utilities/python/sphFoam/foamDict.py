"""Entries of OpenFOAM dictionaries, read by OpenFOAM's own foamDictionary
(so #include, $variables and nested sub-dictionaries are read as the
solvers read them). Scoped names use '/': equationOfState/rho0."""
import subprocess


class FoamDictError(Exception):
    """An entry that is missing or of the wrong kind; the message names the
    file and the entry."""


def entry(path, name, default=None):
    """The value of an entry as text (None or default if it is missing
    and a default is given)"""
    r = subprocess.run(
        ["foamDictionary", "-precision", "17", "-entry", name, "-value",
         str(path)], capture_output=True, text=True)
    if r.returncode != 0:
        if default is not None:
            return default
        raise FoamDictError("%s: entry '%s': %s" % (
            path, name, " ".join(r.stderr.split()[-12:]) or "not found"))
    return r.stdout.strip()


def scalar(path, name, default=None):
    text = entry(path, name, None if default is None else str(default))
    try:
        return float(text)
    except ValueError:
        raise FoamDictError("%s: entry '%s': '%s' is not a number"
                            % (path, name, text))


def vector(path, name, text=None):
    """A vector entry as [x, y, z] (from its text if that is given)"""
    text = text or entry(path, name)
    parts = text.strip("() ").split()
    if not (text.startswith("(") and len(parts) == 3):
        raise FoamDictError("%s: entry '%s': '%s' is not a vector"
                            % (path, name, text))
    return [float(x) for x in parts]


def value(path, name):
    """An entry as a vector, a number or (as text) a word"""
    text = entry(path, name)
    try:
        return vector(path, name, text) if text.startswith("(") else float(text)
    except ValueError:
        return text


word = entry


def keywords(path, name=None):
    """The keywords of a sub-dictionary (of the file without a name), in
    order"""
    r = subprocess.run(["foamDictionary", "-keywords", str(path)]
                       + (["-entry", name] if name else []),
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise FoamDictError("%s: %s" % (path, "entry '%s' is not a sub-dictionary"
                                        % name if name else "not a dictionary"))
    return r.stdout.split()
