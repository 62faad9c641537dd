"""The suite's image comparisons are exact unless a test names its cause
(issue 14): compare_images's default is bit for bit, and a tolerance without
its reason is refused."""
import numpy as np
import pytest

from fixedfunc import testing


def _frame():
    img = np.zeros((8, 8, 4), np.uint8)
    img[..., 3] = 255
    img[2:6, 2:6, 0] = 200
    return img


def test_one_channel_off_by_one_fails_by_default(tmp_path):
    expected, actual = _frame(), _frame()
    actual[3, 4, 1] = 1
    report = testing.compare_images(expected, actual, "off-by-one", results_dir=tmp_path)
    assert report is not None and "1 of 64 pixels differ by more than 0/255 (exact)" in report
    assert "first at x=4, y=3" in report
    with pytest.raises(testing.ImageMismatch):
        testing.assert_images_match(expected, actual, "off-by-one", results_dir=tmp_path)
    assert testing.compare_images(expected, _frame(), "same", results_dir=tmp_path) is None


@pytest.mark.parametrize("allowance", [dict(tol=1), dict(off_threshold=3),
                                       dict(max_off_fraction=0.01), dict(tol=1, why=" ")])
def test_an_allowance_without_its_reason_is_refused(allowance):
    with pytest.raises(testing.AllowanceWithoutReason, match="why="):
        testing.compare_images(_frame(), _frame(), "no-reason", **allowance)


def test_an_allowance_with_its_reason_allows_that_much_and_no_more(tmp_path):
    expected, actual = _frame(), _frame()
    actual[3, 4, 1] = 1
    assert testing.compare_images(expected, actual, "tol", tol=1, why="a test",
                                  results_dir=tmp_path) is None
    actual[5, 5, 2] = 2
    report = testing.compare_images(expected, actual, "tol", tol=1, why="a named cause",
                                    results_dir=tmp_path)
    assert "1 of 64 pixels differ by more than 1/255 (allowed none: a named cause)" in report
    assert testing.compare_images(expected, actual, "tol", tol=1, max_off_fraction=1 / 64,
                                  why="a named cause", results_dir=tmp_path) is None


def test_blank_frames_are_still_refused(tmp_path):
    blank = np.zeros((8, 8, 4), np.uint8)
    assert "blank" in testing.compare_images(blank, blank, "blank", results_dir=tmp_path)


# -- the point tests can fail: point snapping removed from the shaders -----------------
# Legacy points are drawn as core sprites whose position ff_snap_window
# (shaders/point_pars_vertex.glsl) first snaps to llvmpipe's pixel grid, for
# GL_POINTS and glPolygonMode(GL_POINT) alike.  Here the snapping is taken out
# (the sprite stays at the exact window position, under the same margin
# viewport) and the point tests' own scenes, run against Mesa, must fail.
SNAP = "vec4 ff_snap_window(vec4 clip, vec2 win) {"
UNSNAPPED = SNAP + """
    clip.xy = ((vec2(win.x, u_point.y - win.y) - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0)
              * clip.w;
    return clip;"""


@pytest.fixture
def snapping_removed(monkeypatch, tmp_path):
    from fixedfunc import program
    text = program.load_chunk("point_pars_vertex")
    assert SNAP in text, "ff_snap_window moved: update the mutation"
    monkeypatch.setitem(program._chunk_cache, "point_pars_vertex", text.replace(SNAP, UNSNAPPED))
    monkeypatch.setattr(testing, "RESULTS_DIR", tmp_path)  # (the failures' images)


def _check(request):
    def check(scene, width=64, height=64, **kw):
        return testing.check_scene(scene, width, height, "egl", name=request.node.name, **kw)
    return check


CASES = {
    "points-size-3": lambda tp, check: tp.test_points_land_on_llvmpipes_pixels("egl", 3.0, 1.37),
    "points-size-2": lambda tp, check: tp.test_points_at_the_viewports_edges("egl", 2.0),
    "polygon-points-size-3": lambda tp, check: tp.test_polygon_points_land_on_llvmpipes_pixels(
        "egl", 3.0),
    "polygon-points-size-2": lambda tp, check: tp.test_polygon_points_land_on_llvmpipes_pixels(
        "egl", 2.0),
    "polygon-mode": lambda tp, check: tp.test_polygon_mode(check, "GL_QUADS", "GL_FILL",
                                                           "GL_POINT"),
    "edge-flags": lambda tp, check: tp.test_edge_flags(check, "GL_TRIANGLE_FAN", "GL_POINT"),
    "large-points": lambda tp, check: tp.test_wide_lines_and_large_points(check),
}


@pytest.mark.parametrize("case", list(CASES))
def test_point_tests_fail_without_point_snapping(snapping_removed, request, case):
    import test_primitives
    with pytest.raises(testing.ImageMismatch, match=r"pixels differ by more than 0/255") as info:
        CASES[case](test_primitives, _check(request))
    print(info.value)  # (the failure, shown with -s)
