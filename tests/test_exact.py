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
