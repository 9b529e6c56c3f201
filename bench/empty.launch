<launch>
  <!-- Only the master, for bench/bench_receive.py (its processes join it). -->
</launch>
