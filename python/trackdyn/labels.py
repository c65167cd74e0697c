"""Labels of the numbered things in a run file (docs/outputs.md): wheelsets are numbered 1..nw from the leading
one, sleepers 1..ns from the start of the track, sections 1..n in case order; rails are "left" and "right", seen in
the direction of travel. Array positions stay 0-based inside numpy and are never called numbers."""

__all__ = ["RAILS", "rail_position", "wheelset_position", "sleeper_position"]

RAILS = ("left", "right")


def _label_position(kind, label, count, what):
    """Array position of the 1-based ``label`` of ``count`` things of ``kind``."""
    if isinstance(label, bool) or not hasattr(label, "__index__"):
        raise TypeError(f"trackdyn: {kind} {label!r}: expected an integer label (1 = {what})")
    label = int(label)
    if label < 1:
        raise ValueError(f"trackdyn: {kind} {label}: {kind}s are numbered from 1 (1 = {what}), not from 0; "
                         f"this file has {kind}s 1..{count}")
    if label > count:
        raise IndexError(f"trackdyn: {kind} {label} out of range: this file has {kind}s 1..{count}")
    return label - 1


def wheelset_position(wheelset, nw):
    """Array position of wheelset label ``wheelset`` (1 = leading) among ``nw``."""
    return _label_position("wheelset", wheelset, nw, "the leading one")


def sleeper_position(sleeper, ns):
    """Array position of sleeper label ``sleeper`` (1 = the first from the start of the track) among ``ns``."""
    return _label_position("sleeper", sleeper, ns, "the first from the start of the track")


def rail_position(rail):
    """Array position of ``rail``: "left" -> 0, "right" -> 1 (seen in the direction of travel). Rails are selected
    by name only: an integer is a ValueError that names the base (0 and 1 are array positions, not labels)."""
    if isinstance(rail, str):
        try:
            return RAILS.index(rail.strip().lower())
        except ValueError:
            raise ValueError(f"trackdyn: rail {rail!r}: expected \"left\" or \"right\"") from None
    if not isinstance(rail, bool) and hasattr(rail, "__index__"):
        raise ValueError(f"trackdyn: rail {rail!r}: rails are named \"left\" and \"right\" (seen in the direction "
                         f"of travel), not numbered; array position 0 is the left rail, 1 the right")
    raise TypeError(f"trackdyn: rail {rail!r}: expected \"left\" or \"right\"")
