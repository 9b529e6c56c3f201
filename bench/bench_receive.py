#!/usr/bin/env python3
"""What receiving an image costs a rospy node, by the subscription's buff_size (rospy's
recv size): a publisher process streams 1280x720 bgr8 images at 30 Hz on a private
ROS master, and a subscriber process with each buff_size in turn (twice, interleaved)
measures its own CPU and the images' age at its callback. The nodes' IMAGE_BUFF_SIZE
(pointing_gesture.ros.node) was chosen from this table.

Run: bench/bench_receive.py (sourced workspace; ~2.5 min)."""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time

import numpy as np

from private_ros import CpuMeter, LaunchFailed, launched

TOPIC = "/bench_receive/image"
SIZES = (2 ** 16, 2 ** 20, 2 ** 22, 2 ** 24)   # rospy's default, ours, two larger


def publish(width: int, height: int) -> None:
    import rospy
    from sensor_msgs.msg import Image

    rospy.init_node("bench_receive_publisher")
    pub = rospy.Publisher(TOPIC, Image, queue_size=1)
    rng = np.random.default_rng(0)
    images = []
    for _ in range(4):   # varied bytes, so nothing on the way can shortcut a repeat
        msg = Image(width=width, height=height, encoding="bgr8", step=3 * width)
        msg.data = rng.integers(0, 256, (height, width, 3), np.uint8).tobytes()
        images.append(msg)
    rate, i = rospy.Rate(30), 0
    while not rospy.is_shutdown():
        msg = images[i % len(images)]
        msg.header.stamp = rospy.Time.now()
        pub.publish(msg)
        i += 1
        rate.sleep()


def subscribe(buff_size: int, seconds: float) -> None:
    """Prints: images per second, cores, CPU ms an image, age median and p95 ms."""
    import rospy
    from sensor_msgs.msg import Image

    rospy.init_node("bench_receive_subscriber", anonymous=True)
    ages = []

    def on_image(msg):
        ages.append(time.time() - msg.header.stamp.to_sec())

    rospy.Subscriber(TOPIC, Image, on_image, queue_size=1, buff_size=buff_size)
    time.sleep(3.0)   # connected and steady
    del ages[:]
    meter, start = CpuMeter("subscriber", names=()), time.monotonic()
    time.sleep(seconds)
    cores, wall = meter.cores()["subscriber"], time.monotonic() - start
    count = len(ages)
    print(count / wall, cores, 1000.0 * cores * wall / max(count, 1),
          1000.0 * np.median(ages), 1000.0 * np.percentile(ages, 95))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--publish", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--subscribe", type=int, metavar="BUFF_SIZE", help=argparse.SUPPRESS)
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    if args.publish:
        publish(width, height)
        return 0
    if args.subscribe:
        subscribe(args.subscribe, args.seconds)
        return 0
    empty = os.path.join(os.path.dirname(os.path.abspath(__file__)), "empty.launch")
    results = {size: [] for size in SIZES}
    try:
        with launched([empty], "pointing_gesture_bench_receive.log"):
            me = [sys.executable, os.path.abspath(__file__), "--size", args.size,
                  "--seconds", str(args.seconds)]
            publisher = subprocess.Popen(me + ["--publish"])
            try:
                time.sleep(2.0)
                for size in SIZES + SIZES[::-1]:
                    out = subprocess.run(me + ["--subscribe", str(size)], check=True,
                                         capture_output=True, text=True).stdout
                    results[size].append([float(v) for v in out.split()])
            finally:
                publisher.terminate()
                publisher.wait(10)
    except (LaunchFailed, subprocess.CalledProcessError) as why:
        print(why)
        return 1
    print("one rospy subscriber of %s bgr8 images at 30 Hz on %d CPU(s), %.0f s a run, "
          "two runs a size (interleaved), means of the two\n"
          % (args.size, os.cpu_count(), args.seconds))
    print("| buff_size | images / s | cores | CPU ms an image | age at callback, median / "
          "p95 ms |")
    print("|---|---:|---:|---:|---:|")
    for size in SIZES:
        hz, cores, ms, age, age95 = np.mean(results[size], axis=0)
        print("| %d KiB | %.1f | %.3f | %.2f | %.1f / %.1f |"
              % (size // 1024, hz, cores, ms, age, age95))
    return 0


if __name__ == "__main__":
    sys.exit(main())
