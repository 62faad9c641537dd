"""PyOpenGL's availability checks for GL 1.0-2.1, as Mesa 22.3's
compatibility context answers them: every version to 2.1 is there,
ARB_imaging is not (so fixedfunc, like Mesa, lacks its color tables,
convolution, histogram and minmax: README "What is still absent")."""

VERSIONS = ("10", "11", "12", "13", "14", "15", "20", "21")


def _version_check():
    """glInitGl<NN>VERSION(): True, as on Mesa."""
    return True


def _imaging_check():
    """glInitImagingARB(): False, as on Mesa 22.3 (no GL_ARB_imaging)."""
    return False


NAMES = {f"glInitGl{v}VERSION": _version_check for v in VERSIONS}
NAMES["glInitImagingARB"] = _imaging_check
__all__ = sorted(NAMES)
globals().update(NAMES)
