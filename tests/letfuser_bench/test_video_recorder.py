"""VideoRecorder writes MP4s that players decode: H.264, yuv420p, even sizes, index first; atomic."""
from __future__ import annotations

import re
import subprocess
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

from letfuser_bench.callbacks import RouteEnd, VideoRecorder, gif_from_video  # noqa: E402


def video_stream(path: Path) -> dict[str, str | int]:
    """Codec, pixel format and size of the first video stream, as ``ffmpeg -i`` reports them."""
    res = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", str(path)],
                         capture_output=True, text=True)
    m = re.search(r"Stream #\S+.*?: Video: (\w+).*?, (\w+)(?:\(.*?\))?, (\d+)x(\d+)", res.stderr)
    assert m, res.stderr
    return {"codec": m.group(1), "pix_fmt": m.group(2), "width": int(m.group(3)), "height": int(m.group(4))}


def _frames(n: int, h: int, w: int) -> list[np.ndarray]:
    """A moving gradient: smooth enough that H.264 reproduces it closely."""
    y, x = np.mgrid[0:h, 0:w]
    return [np.stack([(x * 255 // w + 3 * k) % 256, y * 255 // h, np.full_like(x, 40 + 4 * k)], -1).astype(np.uint8)
            for k in range(n)]


def _record(folder: Path, frames: list[np.ndarray], **kw) -> VideoRecorder:
    rec = VideoRecorder(folder, **kw)
    rec.on_route_start(SimpleNamespace(job=SimpleNamespace(index=3, route=SimpleNamespace(id="r7"))))
    for f in frames:
        rec.write(f)
    assert not rec.path.exists() and rec._tmp.exists(), "written under .part.mp4 until the route ends"
    rec.on_route_end(RouteEnd(job=None, record=None, completed=True))  # type: ignore[arg-type]
    return rec


def test_mp4_is_h264_yuv420p_even_faststart_and_decodes(tmp_path: Path) -> None:
    frames = _frames(30, 61, 97)  # odd sizes: padded to 62 × 98
    rec = _record(tmp_path, frames)
    assert rec.path == tmp_path / "route_003_r7.mp4" and rec.path.exists()
    assert not list(tmp_path.glob("*.part.*"))
    assert video_stream(rec.path) == {"codec": "h264", "pix_fmt": "yuv420p", "width": 98, "height": 62}
    data = rec.path.read_bytes()
    assert data.index(b"moov") < data.index(b"mdat"), "+faststart puts the index before the media"
    reader = imageio_ffmpeg.read_frames(str(rec.path))
    meta = next(reader)
    decoded = [np.frombuffer(b, np.uint8).reshape(meta["size"][1], meta["size"][0], 3) for b in reader]
    assert len(decoded) == len(frames)
    err = np.abs(decoded[10][:61, :97].astype(int) - frames[10].astype(int)).mean()
    assert err < 6.0, f"decoded frame differs by {err:.1f} grey levels on average"


def test_frame_size_may_not_change_and_frames_are_rgb_uint8(tmp_path: Path) -> None:
    rec = VideoRecorder(tmp_path)
    rec.on_route_start(SimpleNamespace(job=SimpleNamespace(index=0, route=SimpleNamespace(id="0"))))
    with pytest.raises(ValueError, match="uint8"):
        rec.write(np.zeros((8, 8), np.uint8))
    rec.write(np.zeros((8, 8, 3), np.uint8))
    with pytest.raises(ValueError, match="size changed"):
        rec.write(np.zeros((10, 8, 3), np.uint8))
    rec.on_route_end(RouteEnd(job=None, record=None, completed=False))  # type: ignore[arg-type]


def test_gif_beside_the_mp4(tmp_path: Path) -> None:
    rec = _record(tmp_path, _frames(20, 40, 64), gif=True)
    gif = rec.path.with_suffix(".gif")
    assert gif.read_bytes()[:6] == b"GIF89a"
    assert video_stream(gif)["codec"] == "gif" and video_stream(gif)["width"] == 544
    with pytest.raises(RuntimeError, match="ffmpeg"):
        gif_from_video(tmp_path / "missing.mp4", tmp_path / "x.gif")
    assert not (tmp_path / "x.part.gif").exists()
