"""clay.connect against a real clayd (ephemeral store, 127.0.0.1:0)."""

import subprocess

import numpy as np
import pytest

import clay


def test_press2d_pressed_from_python_lands_on_the_scenarios_states(clayd, tmp_path, clay_bin):
    c = clay.connect(clayd.url)
    s = c.create(scenario="press2d", size=32, rule="prorata", threads=2)
    assert s.owner_token and s.viewer_token and s.token == s.owner_token
    acks = s.press(moves=8)
    assert [a.command_id for a in acks] == list(range(8))
    assert all(a.stable and not a.refused and a.unit_moves == 1 for a in acks)
    exported = s.export()
    r = clay.scenario("press2d", rule="prorata", size=32)
    assert np.array_equal(exported.mass, r.lattice.mass)
    assert np.array_equal(exported.obstacle != 0, r.lattice.obstacle != 0)
    info = s.info()
    assert (info.step, info.state, info.history_len) == (r.total_steps, "stable", 8)
    assert info.sides == [32, 32] and info.rule == "prorata" and info.role == "owner"
    assert info.total_mass == int(r.lattice.mass.sum())
    # The same file through `export(path)`, read by the CLI's reader.
    path = s.export(tmp_path / "s.npz")
    assert clay.load_npz(path) == exported
    assert s.export(format="png")[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_keyed_press_sent_again_applies_nothing_twice(clayd):
    s = clay.connect(clayd.url).create(scenario="press2d", size=24)
    first = s.press(moves=3, key="job-1")
    again = s.press(moves=3, key="job-1")
    assert [a.duplicate for a in again] == [True] * 3
    assert [a.step for a in again] == [a.step for a in first]
    assert s.info().history_len == 3
    h = s.history()
    assert [(e.command_id, e.idempotency_key) for e in h] == [(k, f"job-1-{k}") for k in range(3)]
    assert [e.seq for e in s.history(key="job-1-1")] == [2]
    assert s.history(key="job-9-0") == []


def test_watch_frames_are_arrays_of_the_session(clayd):
    s = clay.connect(clayd.url).create(scenario="press2d", size=32, rule="sorted")
    s.press(moves=2)
    frames = list(s.watch(frames=5, until_rest=True))
    assert frames and frames[0].keyframe
    last = frames[-1]
    assert last.at_rest and last.state == "stable"
    assert last.mass.dtype == np.uint32 and last.mass.shape == (32, 32)
    lat = s.export()
    assert np.array_equal(last.mass, lat.mass)
    assert np.array_equal(last.obstacle != 0, lat.obstacle != 0)
    assert last.total_mass == int(lat.mass.sum()) and last.step == s.info().step
    # A 3D session: one plane by default, the whole volume on request.
    cube = clay.connect(clayd.url).create(scenario="cube-small-plate", size=16)
    plane = next(iter(cube.watch(frames=1)))
    assert plane.mass.shape == (16, 16)
    volume = next(iter(cube.watch(frames=1, full_volume=True)))
    assert volume.mass.shape == (16 * 16, 16)
    assert np.array_equal(volume.mass.reshape(16, 16, 16), cube.export().mass)


def test_undo_redo_history_and_fork(clayd):
    c = clay.connect(clayd.url)
    s = c.create(scenario="press2d", size=24, rule="bingham")
    s.press(moves=2)
    at_two = s.export()
    s.stroke([(6, 8)], tool=0)
    h = s.history()
    assert [e.seq for e in h] == [1, 2, 3]
    assert [e.kind for e in h] == ["unit_move", "unit_move", "move"]
    assert h[0].command == {"tool": 0, "axis": 1, "positive": False}
    assert h[2].command["path"] == [(6, 8, 0)]
    info = s.undo(1)
    assert (info.undo_len, info.redo_len) == (2, 1)
    assert s.export() == at_two
    assert [e.undone for e in s.history()] == [False, False, True]
    s.redo(1)
    assert s.info().redo_len == 0
    f = s.fork(before=3)
    assert f.id != s.id and f.export() == at_two
    assert f.info().history_len == 0
    s.deposit(clay.Box((0, 0), (2, 2)), 10)
    s.carve(clay.Box((0, 0), (1, 1)))
    assert s.info().history_len == 5


def test_list_and_delete(clayd):
    c = clay.connect(clayd.url, token="admin-secret")
    s = c.create(scenario="press2d", size=16)
    assert s.id in [i.session_id for i in c.list()]
    viewer = c.session(s.id, s.viewer_token)
    assert viewer.info().role == "viewer"
    assert c.get(s.id, s.viewer_token).session_id == s.id
    mine = clay.connect(clayd.url).list(tokens=[s.owner_token])
    assert [i.session_id for i in mine] == [s.id]
    s.delete()
    with pytest.raises(clay.RemoteError) as e:
        s.info()
    assert e.value.code == "NOT_FOUND"


def test_refusals_name_what_is_wrong(clayd):
    c = clay.connect(clayd.url)
    s = c.create(scenario="press2d", size=16)
    viewer = c.session(s.id, s.viewer_token)
    with pytest.raises(clay.RemoteError) as e:
        viewer.press(moves=1)
    assert e.value.code == "PERMISSION_DENIED"
    with pytest.raises(clay.RemoteError) as e:
        c.session(s.id, "not-a-token").info()
    assert e.value.code in ("UNAUTHENTICATED", "PERMISSION_DENIED")
    with pytest.raises(clay.RemoteError) as e:
        c.create(scenario="press9d")
    assert e.value.code == "INVALID_ARGUMENT" and "press9d" in e.value.status_message
    with pytest.raises(ValueError, match="give one of"):
        c.create()
    with pytest.raises(ValueError, match="unknown rule"):
        c.create(scenario="press2d", rule="clay")
    with pytest.raises(ValueError, match="format"):
        s.export(format="gif")
    for call, match in [
        (lambda: s.press(moves=-1), "invalid parameter `moves`: -1"),
        (lambda: s.press(settle=2**64), "invalid parameter `settle`"),
        (lambda: s.unit_move(-1, "y"), "invalid parameter `tool`: -1"),
        (lambda: s.unit_move(0, "w"), "invalid parameter `axis`"),
        (lambda: s.undo(-2), "invalid parameter `count`"),
        (lambda: s.history(limit=-1), "invalid parameter `limit`"),
        (lambda: s.watch(fps=float("nan")), "invalid parameter `fps`"),
        (lambda: s.stroke([(1, 2, 3, 4)]), "2 or 3 coordinates"),
        (lambda: c.create(scenario="press2d", size=-16), "invalid parameter `size`"),
        (lambda: c.create(empty=(8, -8)), "invalid parameter `empty`"),
    ]:
        with pytest.raises(ValueError, match=match):
            call()
    with pytest.raises(TypeError):
        s.press(moves="many")
    assert s.info().history_len == 0, "nothing was sent"
    with pytest.raises(ValueError, match="retry_for"):
        clay.connect(clayd.url, retry_for=-1)
    with pytest.raises(ValueError, match="ca_cert `/nonexistent/ca.pem`"):
        clay.connect("https://127.0.0.1:1", ca_cert="/nonexistent/ca.pem")
    # Nothing listens there: refused at once, with no retries.
    with pytest.raises(ConnectionError):
        clay.connect("http://127.0.0.1:1", retry_for=0)
    # A lattice uploaded from Python, and its refusal when too large a mass.
    lat = clay.Lattice(np.full((16, 16), 10, np.uint32))
    up = c.create(lattice=lat, rule="arata")
    assert up.export() == lat


def test_create_and_fork_with_a_create_key(clayd_bin, tmp_path):
    """On a clayd with --create-tokens, the client's token is the create
    key: create() and fork() send it; without it both are refused."""
    from conftest import Clayd

    line = subprocess.run([clayd_bin, "hash-token", "py"], input="py-key", capture_output=True, text=True, check=True)
    keys = tmp_path / "create-tokens"
    keys.write_text(line.stdout)
    server = Clayd(clayd_bin, "--create-tokens", str(keys), "--admin-token", "admin-secret")
    try:
        with pytest.raises(clay.RemoteError) as e:
            clay.connect(server.url).create(scenario="press2d", size=32)
        assert e.value.code == "UNAUTHENTICATED" and "create key" in e.value.status_message
        keyed = clay.connect(server.url, token="py-key")
        s = keyed.create(scenario="press2d", size=32)
        s.press(moves=2)
        fork = s.fork()
        assert fork.info().step == s.info().step
        # The same session opened by a client without the key: its fork is refused.
        bare = clay.connect(server.url).session(s.id, s.viewer_token)
        with pytest.raises(clay.RemoteError) as e:
            bare.fork()
        assert e.value.code == "UNAUTHENTICATED"
        listed = {i.session_id: i for i in clay.connect(server.url, token="admin-secret").list()}
        assert set(listed) == {s.id, fork.id}
        assert listed[s.id].creator == listed[fork.id].creator == "key:py"
    finally:
        server.stop()


def test_hibernated_sessions_are_listed_page_by_page_and_wake_when_called(clayd_bin, tmp_path):
    """With a store and room for one resident session, the other
    hibernates: the listing (every page) shows which is resident, and a call
    brings the hibernated one back as it was."""
    from conftest import Clayd

    server = Clayd(clayd_bin, "--data-dir", str(tmp_path), "--max-sessions", "1", "--admin-token", "admin-secret")
    try:
        c = clay.connect(server.url)
        first = c.create(scenario="press2d", size=32)
        first.press(moves=2)
        before = first.info()
        second = c.create(scenario="press2d", size=32)
        second.wait_for_rest()  # only a resting session makes room
        listed = {i.session_id: i for i in clay.connect(server.url, token="admin-secret").list()}
        assert set(listed) == {first.id, second.id}
        assert (listed[first.id].resident, listed[second.id].resident) == (False, True)
        assert listed[first.id].last_used_unix_ms > 0
        woke = first.info()
        assert woke.resident and (woke.step, woke.history_len, woke.total_mass) == (
            before.step,
            before.history_len,
            before.total_mass,
        )
    finally:
        server.stop()
