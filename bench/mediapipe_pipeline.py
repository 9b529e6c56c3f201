#!/usr/bin/env python3
"""mediapipe 0.10.21's own legacy pipeline (FaceDetection(model_selection=1) +
Hands(model_complexity=1)) on a stream of frames; prints per-frame milliseconds as
JSON. Runs in .bench-venv (mediapipe wants numpy < 2 and its own protobuf), started by
bench/bench_detector.py, which compares it with ours on the same frames."""
import json
import sys
import time

import cv2
import mediapipe as mp


def main(paths, frames):
    images = [cv2.imread(p) for p in paths]
    face = mp.solutions.face_detection.FaceDetection(model_selection=1,
                                                      min_detection_confidence=0.5)
    hands = mp.solutions.hands.Hands(static_image_mode=False, max_num_hands=2,
                                     model_complexity=1, min_detection_confidence=0.5)
    times = []
    for i in range(frames):
        rgb = cv2.cvtColor(images[i % len(images)], cv2.COLOR_BGR2RGB)  # as ours converts
        start = time.perf_counter()
        face.process(rgb)
        hands.process(rgb)
        times.append((time.perf_counter() - start) * 1000.0)
    print(json.dumps(times))


if __name__ == "__main__":
    main(sys.argv[2:], int(sys.argv[1]))
