"""The detector's fast paths give the same pixels as the plain OpenCV / numpy computations.

Frame preparation at a whole-number scale, masks filled over their region's box, and
`describe_all` reading masks inside their bounding boxes must change no detection: the plain
computations are the reference here, on seeded random frames (every rounding tie occurs).
"""

from __future__ import annotations

import cv2
import numpy as np

from objnav_mj.agent.detector import describe_all
from objnav_mj.agent.learned_detector import (
    nearest_resize,
    prepare_frame,
    region_confidence,
    region_detections,
)
from objnav_mj.types import Detection


def _frame(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    rgb = rng.integers(0, 256, (480, 640, 3), dtype=np.uint8)
    depth = rng.uniform(0.0, 5.0, (480, 640)).astype(np.float32)
    depth[rng.random((480, 640)) < 0.1] = 0.0  # invalid pixels
    return rgb, depth


def test_whole_number_scale_preparation_matches_opencv():
    for seed in range(3):
        rgb, depth = _frame(seed)
        small_rgb, small_depth = prepare_frame(rgb, depth, 160, 120)
        want_rgb = cv2.resize(rgb, (160, 120), interpolation=cv2.INTER_AREA)
        np.testing.assert_array_equal(small_rgb, want_rgb)
        np.testing.assert_array_equal(small_depth, nearest_resize(depth, 160, 120))
        assert small_rgb.dtype == np.uint8 and small_depth.dtype == np.float32
    # a scale that is not a whole number takes OpenCV's own route
    rgb, depth = _frame(9)
    small_rgb, _ = prepare_frame(rgb, depth, 150, 110)
    np.testing.assert_array_equal(
        small_rgb, cv2.resize(rgb, (150, 110), interpolation=cv2.INTER_AREA)
    )


def _labels(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    label = np.zeros((120, 160), np.uint8)
    for k in range(1, 5):
        r, c = rng.integers(0, 100), rng.integers(0, 140)
        label[r : r + rng.integers(5, 30), c : c + rng.integers(5, 40)] = k
    label[rng.random((120, 160)) < 0.02] = 3  # specks: small regions
    label[119, 0:10:2] = 5  # a label with fewer pixels in all than a region needs
    return label, rng.random((120, 160)).astype(np.float32)


def _plain_regions(label, conf, names, min_px, shape):
    """The reference: every region upsampled over the whole image with OpenCV."""
    out = []
    for k in range(1, len(names)):
        n, comp, stats, _ = cv2.connectedComponentsWithStats(
            (label == k).astype(np.uint8), connectivity=8
        )
        for j in range(1, n):
            if stats[j, cv2.CC_STAT_AREA] >= min_px:
                region = comp == j
                big = cv2.resize(
                    region.astype(np.uint8), shape[::-1], interpolation=cv2.INTER_NEAREST
                )
                out.append((names[k], region_confidence(conf[region]), big.astype(bool)))
    return out


def test_region_masks_match_a_full_upsampling():
    names = ("background", "a", "b", "c", "d", "e")
    for seed in range(4):
        label, conf = _labels(seed)
        for shape in ((480, 640), (300, 500)):  # whole-number scale and not
            dets = region_detections(label, conf, names, 8, shape)
            want = _plain_regions(label, conf, names, 8, shape)
            assert dets and len(dets) == len(want)
            for det, (category, confidence, mask) in zip(dets, want, strict=True):
                assert (det.category, det.confidence) == (category, confidence)
                assert det.mask.dtype == bool
                np.testing.assert_array_equal(det.mask, mask)


def test_describe_all_matches_the_whole_mask_figures():
    _, depth = _frame(4)
    rng = np.random.default_rng(5)
    masks = [np.zeros((480, 640), bool) for _ in range(4)]
    masks[0][100:200, 20:90] = True
    masks[1][300:301, 600:640] = True
    masks[2][rng.random((480, 640)) < 0.01] = True  # scattered
    infos = describe_all([Detection("a", 0.9, m) for m in masks], depth)
    for mask, info in zip(masks, infos, strict=True):
        m, d = mask[1::2, 1::2], depth[1::2, 1::2]
        assert info.pixel_area == int(m.sum()) * 4
        vals = d[m][d[m] > 0]
        if vals.size:
            assert info.distance == float(np.median(vals))
        else:
            assert np.isnan(info.distance)
        cols = np.flatnonzero(m.any(axis=0))
        cx = cols.mean() if cols.size else m.shape[1] / 2
        third = (
            "left" if cx < m.shape[1] / 3 else ("right" if cx >= 2 * m.shape[1] / 3 else "center")
        )
        assert info.region == third
    assert describe_all([], depth) == []


def test_median_is_numpys_median():
    from objnav_mj.agent.detector import median

    rng = np.random.default_rng(1)
    for n in [*range(1, 40), 999, 1000]:
        for dtype in (np.float32, np.float64):
            values = (rng.random(n) * 5.0).astype(dtype)
            if n % 3 == 0:
                values = np.round(values, 1)  # ties between the middle elements
            assert median(values) == float(np.median(values))


def test_a_detections_box_holds_its_mask_and_changes_no_description():
    """The learned detector's regions carry the pixel box that holds their mask; describing
    inside the box gives the figures of describing the whole frame, for any stride."""
    import dataclasses

    names = ("background", "a", "b", "c", "d", "e")
    _, depth = _frame(7)
    for seed in range(4):
        label, conf = _labels(seed)
        dets = region_detections(label, conf, names, 8, (480, 640))
        assert dets and all(d.box is not None for d in dets)
        for det in dets:
            r0, r1, c0, c1 = det.box
            assert det.mask[r0:r1, c0:c1].sum() == det.mask.sum()
        whole = [dataclasses.replace(d, box=None) for d in dets]
        for stride in (1, 2, 3, 4):
            boxed, plain = describe_all(dets, depth, stride), describe_all(whole, depth, stride)
            for a, b in zip(boxed, plain, strict=True):
                assert (a.pixel_area, a.region, a.column) == (b.pixel_area, b.region, b.column)
                assert a.distance == b.distance or (np.isnan(a.distance) and np.isnan(b.distance))
    # not a whole-number scale: no box
    assert all(d.box is None for d in region_detections(label, conf, names, 8, (300, 500)))
