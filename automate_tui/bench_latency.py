"""Measure how long after the last keystroke the diagnostics are up to date, in the real app.

``python -m automate_tui.bench_latency FILE [--runs N]`` opens FILE headless, waits for the
models, then N times types a sentence at a typist's pace (40 ms a key) at the end of the text and
records the time from the last key to the moment the result of that text is on screen. Prints
the median and the worst; model loading is reported separately.
"""

from __future__ import annotations

import argparse
import asyncio
import shutil
import statistics
import tempfile
import time
from pathlib import Path

SENTENCES = (
    " Then, the camera should identify a ring.",
    " When the ring is close to the first arm, the first arm grasped it.",
    " The second arm reaches the peg.",
)


async def measure(
    path: Path, runs: int, key_delay_s: float, classifier: bool = False
) -> dict[str, float | list[float]]:
    from automate_tui.app import AutomateEditApp
    from automate_tui.file_buffer import FileBuffer

    app = AutomateEditApp(FileBuffer.open(path), load_classifier=classifier, cursor_blink=False)
    latencies: list[float] = []
    async with app.run_test(size=(160, 45)) as pilot:
        t0 = time.perf_counter()
        while not (app.applied_version == app.version and app.status.state == "up to date"):
            await pilot.pause(0.01)
        first = time.perf_counter() - t0
        if classifier:
            while not app.status.extra.startswith(("classifier:", "no classifier")):
                await pilot.pause(0.05)
            while not (app.applied_version == app.version and app.status.state == "up to date"):
                await pilot.pause(0.01)
        for i in range(runs):
            doc = app.editor.document
            app.editor.move_cursor((doc.line_count - 1, len(doc.get_line(doc.line_count - 1))))
            for ch in SENTENCES[i % len(SENTENCES)]:
                await pilot.press(ch)
                await asyncio.sleep(key_delay_s)
            last_key = app._last_edit
            target = app.version
            while app.applied_version < target:
                await asyncio.sleep(0.002)
            await pilot.pause()  # and the screen repainted with it
            latencies.append(time.perf_counter() - last_key)
    return {"first_analysis_s": first, "latencies_s": latencies}


def main() -> None:
    parser = argparse.ArgumentParser(prog="python -m automate_tui.bench_latency")
    parser.add_argument("file")
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--key-delay-ms", type=float, default=40.0)
    parser.add_argument("--classifier", action="store_true", help="also load the transformer sentence classifier")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / Path(args.file).name
        shutil.copy(args.file, copy)
        out = asyncio.run(measure(copy, args.runs, args.key_delay_ms / 1000, args.classifier))
    lat = sorted(out["latencies_s"])  # type: ignore[arg-type]
    print(f"first analysis (model loading included): {out['first_analysis_s']:.2f} s")
    print(
        f"diagnostics up to date after the last key: median {statistics.median(lat) * 1000:.0f} ms, "
        f"worst {lat[-1] * 1000:.0f} ms over {len(lat)} runs"
    )


if __name__ == "__main__":
    main()
