import numpy as np
import pytest

from pointing_gesture.boxes import FACE, HAND, Box, Detection
from pointing_gesture.tracking import TrackerBank, TrackerOptions, iou_matrix

DT = 1.0 / 30.0


def det(label, cx, cy, size):
    return Detection(label, Box(cx, cy, size, size), 0.9)


def test_iou_matrix():
    a = np.array([[10, 10, 10, 10], [100, 100, 10, 10]], float)
    b = np.array([[15, 10, 10, 10]], float)
    assert iou_matrix(a, b)[:, 0] == pytest.approx([50 / 150, 0.0])


def test_birth_after_min_hits_and_stable_id():
    bank = TrackerBank(TrackerOptions(min_hits=3))
    outs = [bank.update([det(FACE, 100 + 2 * i, 100, 50)], i * DT) for i in range(10)]
    assert outs[0] == [] and outs[1] == []
    assert len(outs[2]) == 1
    assert {o[0].track_id for o in outs[2:]} == {1}


def test_an_ended_track_is_gone_and_its_next_match_is_a_new_unborn_track():
    bank = TrackerBank(TrackerOptions(min_hits=3))
    for i in range(3):
        out = bank.update([det(HAND, 100, 100, 30), det(FACE, 300, 100, 50)], i * DT)
    ids = {o.label: o.track_id for o in out}
    bank.end(ids[HAND])
    assert [t.label for t in bank.tracks] == [FACE]
    out = bank.update([det(HAND, 100, 100, 30), det(FACE, 300, 100, 50)], 3 * DT)
    assert [o.track_id for o in out] == [ids[FACE]]   # the hand again: unborn
    assert len(bank.tracks) == 2


def test_ids_survive_a_crossing():
    bank = TrackerBank()
    ids = []
    for i in range(60):
        a = det(FACE, 100 + 6 * i, 200, 60)     # left to right
        b = det(FACE, 460 - 6 * i, 215, 45)     # right to left, a little lower
        out = bank.update([a, b], i * DT)
        ids.append({round(o.box.width): o.track_id for o in out})
    assert ids[5] == ids[-1]  # same id for the big and the small face after crossing
    assert len(set(ids[-1].values())) == 2


def test_prediction_through_misses_then_death():
    bank = TrackerBank(TrackerOptions(min_hits=2, max_misses=4))
    t = 0
    for i in range(10):
        out = bank.update([det(HAND, 100 + 5 * i, 300, 40)], t)
        t += DT
    first_id = out[0].track_id
    for i in range(10, 13):  # three missed frames: predicted along its motion
        out = bank.update([], t)
        t += DT
        assert out[0].track_id == first_id
        assert out[0].box.cx == pytest.approx(100 + 5 * i, abs=3)
        assert out[0].score < 0.9
    out = bank.update([det(HAND, 165, 300, 40)], t)  # comes back where predicted
    t += DT
    assert out[0].track_id == first_id
    for _ in range(6):  # gone for longer than max_misses: the track dies
        out = bank.update([], t)
        t += DT
    assert out == []
    for _ in range(2):
        out = bank.update([det(HAND, 165, 300, 40)], t)
        t += DT
    assert out[0].track_id != first_id


def test_labels_never_match_each_other():
    bank = TrackerBank(TrackerOptions(min_hits=1, hand_min_hits=1))
    bank.update([det(FACE, 100, 100, 50)], 0.0)
    out = bank.update([det(HAND, 100, 100, 50)], DT)
    assert sorted(o.label for o in out) == [HAND, FACE]
    assert len({o.track_id for o in out}) == 2


def test_smoothing_reduces_jitter():
    rng = np.random.default_rng(0)
    bank = TrackerBank(TrackerOptions(min_hits=1))
    raw, smooth = [], []
    for i in range(120):
        cx = 300 + rng.normal(0, 4)
        out = bank.update([det(FACE, cx, 200, 60)], i * DT)
        if i > 20:
            raw.append(cx)
            smooth.append(out[0].box.cx)
    assert np.std(smooth) < 0.6 * np.std(raw)


def test_hands_may_be_born_after_fewer_hits_than_faces():
    bank = TrackerBank(TrackerOptions(min_hits=3, hand_min_hits=2))
    born = []
    for i in range(3):
        out = bank.update([det(HAND, 100, 300, 40), det(FACE, 300, 100, 40)], i * DT)
        born.append(sorted(d.label for d in out))
    assert born == [[], [HAND], sorted([HAND, FACE])]
    assert TrackerOptions(min_hits=4, hand_min_hits=0).hits_to_birth(HAND) == 4  # 0: min_hits
    with pytest.raises(ValueError):
        TrackerOptions(hand_min_hits=-1)


