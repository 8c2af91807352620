"""Metrics on hand-made paths with known answers."""

import math

import numpy as np
import pytest

from objnav_mj.sim import metrics


def test_path_length_of_an_l_shaped_path():
    path = np.array([[0, 0], [3, 0], [3, 4]], dtype=float)
    assert metrics.path_length(path) == pytest.approx(7.0)
    assert metrics.path_length(path[:1]) == 0.0


def test_success_needs_stop_and_distance():
    assert metrics.is_success(True, 0.09, 0.1)
    assert not metrics.is_success(True, 0.11, 0.1)
    assert not metrics.is_success(False, 0.0, 0.1)


def test_spl_for_optimal_detour_and_failure():
    assert metrics.spl(True, 5.0, 5.0) == pytest.approx(1.0)
    assert metrics.spl(True, 5.0, 10.0) == pytest.approx(0.5)
    # a path shorter than d0 (stopped early inside the success radius) is capped at 1
    assert metrics.spl(True, 5.0, 4.9) == pytest.approx(1.0)
    assert metrics.spl(False, 5.0, 5.0) == 0.0


def test_soft_spl_counts_progress():
    # walked 6 m, ended 2 m (geodesic) from the goal that was 4 m away: progress 0.5
    assert metrics.soft_spl(4.0, 2.0, 6.0) == pytest.approx(0.5 * 4.0 / 6.0)
    # moving away gives zero, not negative
    assert metrics.soft_spl(4.0, 5.0, 3.0) == 0.0
    assert metrics.soft_spl(4.0, math.inf, 3.0) == 0.0
    assert metrics.soft_spl(4.0, 0.0, 4.0) == pytest.approx(1.0)


def test_min_distance_to_points():
    pts = np.array([[1.0, 0.0, 0.0], [0.0, 3.0, 0.0]])
    assert metrics.min_distance_to_points(np.array([0.0, 0.0]), pts) == pytest.approx(1.0)
    assert metrics.min_distance_to_points(np.array([0.0, 0.0]), np.zeros((0, 3))) == math.inf
