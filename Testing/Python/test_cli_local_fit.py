"""mimesh build --epsilon (the local fitting of paper section 3.3) and the adaptive MIMesh
through info, extract, error and render (--level leaves), and the refusals of bad values."""
import json

import pytest


@pytest.fixture(scope="module")
def adaptive(mimesh, build_dir, tmp_path_factory):
    """The small synthetic cactus pair, fitted locally at epsilon 0.005 from M^1."""
    out = tmp_path_factory.mktemp("local") / "cactus.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--level", 1,
               "--epsilon", 0.005, "-o", out, "--json")
    assert r.returncode == 0, r.stdout + r.stderr
    return out, json.loads(r.stdout)


def test_build_reports_the_local_fitting(adaptive):
    out, report = adaptive
    assert out.exists()
    assert report["level"] == 1 and report["epsilon"] == 0.005
    local = report["fit"]["local"]
    assert local["error_splits"] > 0
    assert local["max_level"] > 1
    # The per-input report: K entries, quantiles in order, the splits asked by one input alone.
    assert len(local["inputs"]) == 2
    for i in local["inputs"]:
        assert 0 <= i["leaf_error_median"] <= i["leaf_error_p90"] <= i["leaf_error_max"]
    assert sum(i["splits_asked_by_it_alone"] for i in local["inputs"]) <= local["error_splits"]


def test_info_lists_the_leaves_and_closure_of_every_level(mimesh, adaptive):
    out, report = adaptive
    r = mimesh("info", out, "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["max_level"] == report["fit"]["local"]["max_level"]
    assert info["complete_level"] >= 1
    levels = info["levels"]
    assert len(levels) == info["max_level"] + 1
    # Every hierarchy face is a leaf or split in four: faces = base faces + 4 * splits.
    leaves = sum(l["leaves"] for l in levels)
    assert (report["fit"]["faces"] - leaves) * 4 == report["fit"]["faces"] - info["base"]["faces"]
    # Each cut: its leaves and split faces' children, two triangles per bisected face.
    assert all(l["closure_faces"] % 2 == 0 for l in levels)


def test_extract_and_error_of_the_leaves(mimesh, adaptive, tmp_path):
    out, _ = adaptive
    target = tmp_path / "leaves.obj"
    r = mimesh("extract", out, "--level", "leaves", "--target", 1, "-o", target, "--json")
    assert r.returncode == 0, r.stderr
    extracted = json.loads(r.stdout)
    assert extracted["level"] == "leaves"
    r = mimesh("error", out, "--level", "leaves", "--json")
    assert r.returncode == 0, r.stderr
    error = json.loads(r.stdout)
    assert error["level"] == "leaves"
    assert [i["faces"] for i in error["inputs"]] == [extracted["faces"]] * 2
    assert all(0 <= i["rms_percent"] <= i["max_percent"] for i in error["inputs"])


def test_render_draws_the_leaves(mimesh, adaptive, tmp_path):
    out, _ = adaptive
    png = tmp_path / "leaves.png"
    r = mimesh("render", out, "--level", "leaves", "--weights", "0.5,0.5", "--size", "160x120",
               "--edges", "-o", png)
    assert r.returncode == 0, r.stderr
    assert png.exists()


@pytest.mark.parametrize("epsilon", ["0", "-0.01", "nan"])
def test_build_refuses_an_epsilon_that_is_no_positive_number(mimesh, build_dir, tmp_path, epsilon):
    out = tmp_path / "never.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--epsilon", epsilon, "-o", out)
    assert r.returncode == 1
    assert "the local fitting's epsilon is " in r.stderr, r.stderr
    assert ": it must be a number greater than 0" in r.stderr, r.stderr
    assert not out.exists()


def test_build_refuses_a_maximum_level_under_the_uniform_one(mimesh, build_dir, tmp_path):
    out = tmp_path / "never.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--level", 3,
               "--epsilon", 0.01, "--max-level", 2, "-o", out)
    assert r.returncode == 1
    assert "the local fitting's maximum level 2 is under the uniform level 3 it starts from" in r.stderr
    assert not out.exists()


def test_a_level_that_is_no_number_nor_leaves_is_refused(mimesh, adaptive, tmp_path):
    out, _ = adaptive
    r = mimesh("extract", out, "--level", "deepest", "--target", 0, "-o", tmp_path / "never.obj")
    assert r.returncode != 0
    assert "'deepest' is neither a level (0, 1, 2, ...) nor 'leaves'" in r.stderr, r.stderr
    assert not (tmp_path / "never.obj").exists()


def test_build_to_a_face_budget(mimesh, build_dir, tmp_path):
    out = tmp_path / "budget.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--max-faces", 1000,
               "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["max_faces"] == 1000
    r = mimesh("error", out, "--level", "leaves", "--json")
    assert r.returncode == 0, r.stderr
    assert all(i["faces"] >= 1000 for i in json.loads(r.stdout)["inputs"])


def test_build_with_the_two_sided_error_splits_at_least_the_faces_of_eq_3(mimesh, build_dir,
                                                                         adaptive, tmp_path):
    out = tmp_path / "two_sided.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--level", 1,
               "--epsilon", 0.005, "--two-sided", "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["two_sided"] is True and adaptive[1]["two_sided"] is False
    # Its error is at least eq. (3)'s on every face, so it splits every face eq. (3) splits.
    assert report["fit"]["local"]["error_splits"] >= adaptive[1]["fit"]["local"]["error_splits"]


def test_build_refuses_the_two_sided_error_without_local_fitting(mimesh, build_dir, tmp_path):
    out = tmp_path / "never.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--two-sided", "-o", out)
    assert r.returncode == 1
    assert ("--two-sided is a setting of the local fitting: give --epsilon or --max-faces too"
            in r.stderr), r.stderr
    assert not out.exists()


def test_build_refuses_a_face_budget_under_the_base_mesh(mimesh, build_dir, tmp_path):
    out = tmp_path / "never.mimesh"
    r = mimesh("build", build_dir / "Data" / "cactus_scaled.base.json", "--max-faces", 10, "-o", out)
    assert r.returncode == 1
    assert "the local fitting's face budget 10 is under the base mesh's 84 faces" in r.stderr, r.stderr
    assert not out.exists()


def test_plot_draws_the_epsilon_sweep_and_the_face_budget_curve(mimesh, build_dir, adaptive, tmp_path):
    """Uniform levels, local fits by epsilon and by face budget: one series of each kind per
    input, each local fit one point at its leaves' face count, next to decimation."""
    base = build_dir / "Data" / "cactus_scaled.base.json"
    uniform, budget = tmp_path / "uniform.mimesh", tmp_path / "budget.mimesh"
    assert mimesh("build", base, "--level", 2, "-o", uniform).returncode == 0
    assert mimesh("build", base, "--max-faces", 500, "-o", budget).returncode == 0
    eps, _ = adaptive
    png = tmp_path / "plot.png"
    r = mimesh("plot", uniform, eps, budget, "-o", png, "--json")
    assert r.returncode == 0, r.stderr
    series = {(s["input"], s["kind"]): s for s in json.loads(r.stdout)["series"]}
    leaves = json.loads(mimesh("error", eps, "--level", "leaves", "--json").stdout)["inputs"]
    names = {name for name, _ in series}
    assert len(names) == 2 and len(series) == 2 * 4
    for name in names:
        assert series[(name, "MIMesh, uniform levels")]["faces"] == [84, 336, 1344]
        assert len(series[(name, "MIMesh, local fit (face budget)")]["faces"]) == 1
        assert series[(name, "MIMesh, local fit (face budget)")]["faces"][0] >= 500
        assert series[(name, "MIMesh, local fit (epsilon sweep)")]["faces"] == [leaves[0]["faces"]]
    assert png.exists()


def test_plot_refuses_files_of_other_inputs(mimesh, build_dir, adaptive, tmp_path):
    other = tmp_path / "other.mimesh"
    r = mimesh("build", build_dir / "Data" / "hand_bent.base.json", "--level", 1, "-o", other)
    assert r.returncode == 0, r.stderr
    eps, _ = adaptive
    png = tmp_path / "never.png"
    r = mimesh("plot", eps, other, "-o", png)
    assert r.returncode == 1
    assert f"{other} names other inputs than {eps}; plot files of one set of inputs" in r.stderr
    assert not png.exists()
