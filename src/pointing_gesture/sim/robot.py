"""A kinematic differential-drive robot that drives to a goal pose: turn toward the
goal, drive, then turn to the goal's heading. Enough of move_base for the demo."""
from __future__ import annotations

import math
from dataclasses import dataclass


def wrap(angle: float) -> float:
    return math.remainder(angle, 2.0 * math.pi)


@dataclass
class UnicycleRobot:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    max_speed: float = 0.5          # m/s
    max_turn_rate: float = 1.0      # rad/s
    position_tolerance: float = 0.05
    heading_tolerance: float = 0.05

    def step(self, dt: float, goal_x: float, goal_y: float, goal_yaw: float) -> bool:
        """Moves for dt seconds toward the goal; True once there (position and heading)."""
        dx, dy = goal_x - self.x, goal_y - self.y
        distance = math.hypot(dx, dy)
        if distance > self.position_tolerance:
            bearing = wrap(math.atan2(dy, dx) - self.yaw)
            turn = max(-self.max_turn_rate * dt, min(self.max_turn_rate * dt, bearing))
            self.yaw = wrap(self.yaw + turn)
            if abs(bearing) < 0.3:  # roughly facing it: drive, slowing on arrival
                advance = min(self.max_speed * dt, distance)
                self.x += advance * math.cos(self.yaw)
                self.y += advance * math.sin(self.yaw)
            return False
        error = wrap(goal_yaw - self.yaw)
        if abs(error) > self.heading_tolerance:
            self.yaw = wrap(self.yaw + max(-self.max_turn_rate * dt,
                                           min(self.max_turn_rate * dt, error)))
            return False
        return True
