"""The morph viewer (Apps/web, three.js) in Debian's headless Chromium (puppeteer-core, no
browser download; Testing/Scripts/web_screenshot.js), served by Apps/web/serve.py on localhost:
its picture of a blend is compared with `mimesh render`'s OSMesa picture of the same blend from
the same camera (the viewer reproduces vtkMIMeshRenderImage's). The thresholds: the shapes'
silhouettes (pixels away from the white background) overlap with an intersection over union of
at least 0.97, and inside both the colours differ by at most 20 levels of 255 on average (the
shading differs: the viewer blends the glTF normals linearly, three.js lights differently)."""
import json
import os
import pathlib
import subprocess

import numpy
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
SIZE = "400x300"


@pytest.fixture(scope="module")
def exported(mimesh, build_dir, tmp_path_factory):
    """The quadrupeds at M3, built and exported (.mimesh, .glb)."""
    d = tmp_path_factory.mktemp("web")
    r = mimesh("build", build_dir / "Data" / "quadrupeds.json", "--level", 3, "-o", d / "q.mimesh")
    assert r.returncode == 0, r.stdout + r.stderr
    r = mimesh("export", d / "q.mimesh", "--level", 3, "-o", d / "q.glb")
    assert r.returncode == 0, r.stderr
    return d / "q.mimesh", d / "q.glb"


@pytest.fixture(scope="module")
def server(exported, build_dir):
    """serve.py on a free port; its URL."""
    p = subprocess.Popen(["/usr/bin/python3", str(ROOT / "Apps" / "web" / "serve.py"), str(exported[1]),
                          "--port", "0", "--tools", str(build_dir / "tools")],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = p.stdout.readline()
    assert line.startswith("serving "), line + p.stdout.read()
    yield line.split(" at ")[1].strip()
    p.terminate()
    p.wait(timeout=10)


def screenshot(build_dir, url, weights, out):
    env = dict(os.environ, NODE_PATH=str(build_dir / "tools" / "node_modules"))
    r = subprocess.run(["node", str(ROOT / "Testing" / "Scripts" / "web_screenshot.js"), url,
                        ",".join(map(str, weights)), SIZE, str(out), "5"],
                       capture_output=True, text=True, env=env, timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3].astype(float)


@pytest.mark.parametrize("weights", [(1, 0, 0), (0.2, 0.3, 0.5), (0, 0, 1)])
def test_the_viewer_shows_the_blend_mimesh_render_shows(mimesh, build_dir, exported, server, scratch, weights):
    web, ref = scratch / "web.png", scratch / "render.png"
    report = screenshot(build_dir, server, weights, web)
    assert report["faces"] == 6400
    assert report["names"] == ["cow", "bull", "triceratops"]
    assert report["weights"] == pytest.approx(list(weights))
    r = mimesh("render", exported[0], "--level", 3, "--weights", ",".join(map(str, weights)),
               "--color", "plain", "--size", SIZE, "-o", ref)
    assert r.returncode == 0, r.stderr
    a, b = pixels(web), pixels(ref)
    assert a.shape == b.shape
    inside_a = numpy.abs(a - 255).max(axis=2) > 8
    inside_b = numpy.abs(b - 255).max(axis=2) > 8
    both = inside_a & inside_b
    iou = both.sum() / (inside_a | inside_b).sum()
    colour = numpy.abs(a - b)[both].mean()
    assert iou >= 0.97 and colour <= 20, f"IoU {iou:.4f}, colour difference {colour:.1f} ({web}, {ref})"


def test_weights_stay_convex(build_dir, server, scratch):
    report = screenshot(build_dir, server, (2, 0, 2), scratch / "web.png")
    assert report["weights"] == pytest.approx([0.5, 0, 0.5])
