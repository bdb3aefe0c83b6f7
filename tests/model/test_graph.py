"""The assembly graph G = (V, E) and its relative poses."""

from __future__ import annotations

import json

import pytest

from wbm_gen.cli.main import main
from wbm_gen.model import Brick, assembly_graph, graph_to_dict, graph_to_dot, load_task, make_task


def test_edges_shared_studs_and_relative_pose(profile):
    task = make_task([
        Brick("a", "brick_4x2", "red", (0.0, 0.148, 0.0), (0, 0, 0)),
        Brick("b", "brick_2x2", "blue", (0.016, 0.148, 0.0191), (0, 0, 0)),
        Brick("c", "brick_4x2", "green", (-0.032, 0.148, 0.0191), (0, 0, 90)),
        Brick("d", "brick_4x2", "green", (0.0, 0.148, 0.0382), (0, 0, 0)),
    ])
    g = assembly_graph(task, profile)
    assert set(g.edges) == {("a", "b"), ("a", "c"), ("b", "d"), ("c", "d")}
    assert g.edges["a", "b"]["shared_studs"] == 4
    assert g.edges["a", "c"]["shared_studs"] == 2
    pose = g.edges["a", "b"]["pose"]
    assert (pose.dx, pose.dy, pose.dz, pose.yaw) == pytest.approx((0.016, 0.0, 0.0191, 0.0))
    # v's offset expressed in u's frame: c (yaw 90) sees d at +x world = -y in its frame
    pc = g.edges["c", "d"]["pose"]
    assert (pc.dx, pc.dy, pc.yaw) == pytest.approx((0.0, -0.032, 270.0))
    assert g.nodes["d"]["layer"] == 2


def test_graph_of_released_task_is_connected(dataset, profile):
    import networkx as nx

    g = assembly_graph(load_task(dataset / "benchmark_tasks/tier4/task_001.yaml"), profile)
    assert nx.is_weakly_connected(g) and nx.is_directed_acyclic_graph(g)


def test_graph_cli_json_and_dot(dataset, capsys):
    path = str(dataset / "benchmark_tasks/tier2/task_001.yaml")
    assert main(["graph", path]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["nodes"]) == 3 and len(data["edges"]) == 2
    assert {"u", "v", "shared_studs", "translation", "yaw"} <= set(data["edges"][0])
    assert main(["graph", path, "--format", "dot"]) == 0
    dot = capsys.readouterr().out
    assert dot.startswith("digraph") and dot.count("->") == 2


def test_graph_cli_bad_file_is_one_line(tmp_path, capsys):
    p = tmp_path / "x.yaml"
    p.write_text("blocks: 3\n")
    assert main(["graph", str(p)]) == 1
    err = capsys.readouterr().err
    assert "x.yaml" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_dot_escapes_names(profile):
    g = assembly_graph(make_task([Brick('q"x', "brick_2x2", "red", (0.0, 0.148, 0.0))]), profile)
    assert '\\"' in graph_to_dot(g)
    assert graph_to_dict(g)["edges"] == []
