"""The discrete PID controller used by the expert and the LeTFuser agent
(TransFuser family): integral = mean of a window of the last ``n`` errors,
derivative = last difference."""
from __future__ import annotations

from collections import deque

__all__ = ["PIDController"]


class PIDController:
    """Discrete PID: ``u = K_P·e + K_I·mean(window) + K_D·(e_t − e_{t−1})``.

    The window holds the last ``n`` errors and starts as ``n`` zeros (so the
    integral ramps up over ``n`` calls), exactly as the reference code's
    controller. Call :meth:`step` once per tick.
    """

    def __init__(self, k_p: float = 1.0, k_i: float = 0.0, k_d: float = 0.0, n: int = 20) -> None:
        self.k_p, self.k_i, self.k_d = float(k_p), float(k_i), float(k_d)
        self.n = int(n)
        self._window: deque[float] = deque([0.0] * self.n, maxlen=self.n)

    def reset(self) -> None:
        """Clear the error history."""
        self._window = deque([0.0] * self.n, maxlen=self.n)

    def step(self, error: float) -> float:
        """Push ``error`` and return the control output."""
        self._window.append(float(error))
        if len(self._window) >= 2:
            integral = sum(self._window) / len(self._window)
            derivative = self._window[-1] - self._window[-2]
        else:
            integral = derivative = 0.0
        return self.k_p * error + self.k_i * integral + self.k_d * derivative
