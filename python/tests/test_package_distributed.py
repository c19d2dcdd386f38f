"""omega_cable.distributed.sweep on a Dask LocalCluster of 2 worker processes: bit-identical to
the local sweep and to the CLI's sweep.csv whatever the workers and chunks, Parquet output,
progress bar, errors before scheduling, and a worker killed mid-sweep loses no chunk."""

import os
import signal
import time

import pytest

from conftest import assert_table_equals_csv, import_omega_cable, read_csv, run_cli

oc = import_omega_cable()
try:
    from distributed import Client, LocalCluster
    from omega_cable import distributed as od
except ImportError as e:  # never skip: say how to get it
    pytest.fail(f"dask.distributed not importable ({e}): pip install -r python/requirements.txt",
                pytrace=False)

GRID = {"phi_deg": "2:88:6", "theta_deg": "2:88:6", "latitude_deg": [55, 60]}  # 15 x 15 x 2


def _cluster(n_workers):
    return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                        dashboard_address=":0", silence_logs=40)


@pytest.fixture(scope="module")
def client():
    with _cluster(2) as cluster, Client(cluster) as c:
        c.wait_for_workers(2, timeout=60)
        yield c


@pytest.fixture(scope="module")
def local():
    return oc.sweep(GRID, step_s=1800)


def test_two_workers_equal_the_local_sweep_and_the_cli(client, local, omega_cable_cli, tmp_path):
    table = od.sweep(client, GRID, step_s=1800, progress=False)
    assert table.equals(local)
    assert table.schema.equals(local.schema)  # with the field metadata (units)
    run_cli(omega_cable_cli, "sweep", "--phi", "2:88:6", "--theta", "2:88:6", "--latitude", "55:60:5",
            "--step", "1800", "--no-plots", "--out", str(tmp_path))
    header, rows = read_csv(tmp_path / "sweep.csv")
    assert_table_equals_csv(table, header, rows)


@pytest.mark.parametrize("chunk_size", [1, 7, 450])
def test_any_chunk_size_gives_the_same_table(client, local, chunk_size):
    table = od.sweep(client, GRID, step_s=1800, chunk_size=chunk_size, progress=False)
    assert table.equals(local)
    stats = __import__("json").loads(table.schema.metadata[b"omega_cable"])["distributed"]
    assert stats["chunks"] == -(-450 // chunk_size)


def test_one_worker_gives_the_same_table(local):
    with _cluster(1) as cluster, Client(cluster) as c:
        table = od.sweep(c, GRID, step_s=1800, chunk_size=50, progress=False)
    assert table.equals(local)


def test_parquet_dataset_streams_chunks_and_equals_the_table(client, local, tmp_path):
    out = tmp_path / "sweep.parquet"
    dataset = od.sweep(client, GRID, step_s=1800, chunk_size=64, parquet=out, progress=False)
    files = sorted(out.glob("part-*.parquet"))
    assert len(files) == 8
    assert dataset.to_table().equals(local)
    with pytest.raises(ValueError, match="not an empty directory"):
        od.sweep(client, GRID, step_s=1800, parquet=out)


def test_progress_bar_is_dasks(client, capsys):
    od.sweep(client, {"phi_deg": "10:80:10", "theta_deg": "10:80:10"}, step_s=3600, chunk_size=4,
             progress=True)
    out = capsys.readouterr().out
    assert "Completed" in out and "100%" in out, out[-500:]


def _scheduler_tasks(client):
    return client.run_on_scheduler(lambda dask_scheduler: len(dask_scheduler.tasks))


@pytest.mark.parametrize(
    "kwargs, error",
    [
        (dict(grid={"phi_deg": []}), ValueError),
        (dict(grid={"phi_deg": "10:80:10"}, phi_deg=5), TypeError),
        (dict(grid={"phi_deg": "10:80:10"}, tension_max=1), TypeError),
        (dict(grid={"phi_deg": "10:80:10"}, pv_mass_kg=-5), ValueError),
        (dict(grid={"phi_deg": "10:80:10"}, chunk_size=0), ValueError),
        (dict(grid={"phi_deg": "10:80:10"}, chunk_size=2.5), TypeError),
        (dict(grid={"phi_deg": "10:80:10"}, step_s=-1), ValueError),
    ],
)
def test_bad_input_is_rejected_before_anything_is_scheduled(client, kwargs, error):
    deadline = time.time() + 30  # the tasks of earlier tests are forgotten asynchronously
    while _scheduler_tasks(client) and time.time() < deadline:
        time.sleep(0.1)
    before = _scheduler_tasks(client)
    assert before == 0, "tasks of earlier tests still on the scheduler"
    grid = kwargs.pop("grid")
    with pytest.raises(error):
        od.sweep(client, grid, **kwargs)
    assert _scheduler_tasks(client) == before


@pytest.mark.parametrize("allowed_failures", [None, 0])
def test_a_worker_killed_mid_sweep_loses_no_chunk(allowed_failures):
    """Default: Dask reschedules the chunks of the dead worker. allowed-failures 0: Dask gives
    up on them at once (KilledWorker) and omega_cable resubmits them."""
    import dask

    # 60 s steps make each layout ~6x dearer than at 360 s: the sweep lasts long enough to kill.
    grid = {"phi_deg": "5:85:4", "theta_deg": "5:85:4", "latitude_deg": [60, 65]}  # 21 x 21 x 2
    expected = oc.sweep(grid, step_s=60)
    killed = {}
    config = {} if allowed_failures is None else {"distributed.scheduler.allowed-failures": allowed_failures}
    with dask.config.set(config), _cluster(2) as cluster, Client(cluster) as c:
        c.wait_for_workers(2, timeout=60)
        pids = c.run(os.getpid)

        def on_chunk(start, rows, done):
            if done == 3 and not killed:
                processing = c.processing()
                victim = max(pids, key=lambda a: len(processing.get(a, ())))
                killed["in_flight"] = len(processing.get(victim, ()))
                killed["pid"] = pids[victim]
                os.kill(pids[victim], signal.SIGKILL)

        t0 = time.perf_counter()
        table = od.sweep(c, grid, step_s=60, chunk_size=12, progress=False, on_chunk=on_chunk)
        seconds = time.perf_counter() - t0
        stats = __import__("json").loads(table.schema.metadata[b"omega_cable"])["distributed"]
        c.wait_for_workers(2, timeout=60)  # the nanny restarted the worker
        after = c.run(os.getpid)
    assert killed, "the worker was not killed (sweep finished before 3 chunks?)"
    with pytest.raises(ProcessLookupError):
        os.kill(killed["pid"], 0)
    assert killed["pid"] not in after.values()
    assert killed["in_flight"] >= 1, "the killed worker had no chunk in flight"
    assert stats["chunks"] == -(-882 // 12)
    assert table.equals(expected), "a chunk was lost or changed"
    assert table.column("index").to_pylist() == list(range(882))
    if allowed_failures == 0:
        assert stats["resubmitted"] >= 1, "Dask gave up on the lost chunks: omega_cable must resubmit them"
    print(f"killed pid {killed['pid']} with {killed['in_flight']} chunk(s) in flight; "
          f"{stats['resubmitted']} resubmitted by omega_cable, the rest rescheduled by Dask; {seconds:.1f} s")
