"""Time to compute the HRP-2 preview gains and to track a 10 s, 2-axis ZMP reference at 5 ms.

Run: python bench/bench_preview.py
"""

import time

import numpy as np

from stepover_cli.planner.preview_control import preview_gains, track

COM_HEIGHT, DT, PREVIEW_TIME = 0.814, 0.005, 1.6  # HRP-2
Q_ERROR, R_INPUT = 1.0, 1e-9  # the paper profile's LQ weights
REPEATS = 20


def walking_reference(duration: float) -> np.ndarray:
    """(N, 2) ZMP under alternating footholds, 0.8 s steps of 0.2 m, +-0.095 m laterally."""
    t = np.arange(round(duration / DT)) * DT
    step = np.clip(np.floor((t - 1.6) / 0.8) + 1, 0, None)
    lateral = np.where(step > 0, 0.095 * (-1.0) ** step, 0.0)
    return np.column_stack([0.2 * step, lateral])


def best_time(function, repeats: int = REPEATS) -> float:
    """Shortest wall time of repeats calls, s."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    start = time.perf_counter()
    gains = preview_gains(COM_HEIGHT, DT, PREVIEW_TIME, Q_ERROR, R_INPUT)
    gains_time = time.perf_counter() - start
    reference = walking_reference(10.0)
    track_time = best_time(lambda: track(gains, reference))
    print(f"preview gains (NL = {gains.preview_steps}, first call): {gains_time * 1e3:.2f} ms")
    print(
        f"track {reference.shape[0]} samples x 2 axes (best of {REPEATS}): "
        f"{track_time * 1e3:.2f} ms"
    )


if __name__ == "__main__":
    main()
