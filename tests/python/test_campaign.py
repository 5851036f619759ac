"""Threshold-calibration campaigns (examples/campaign.py): reproducible sampling, the same table
on the native experiment FMU and on the five-FMU chain, serially and on a 2-worker Dask
LocalCluster (reached by address, as an existing cluster), no scenario lost or duplicated when a worker process is killed mid-campaign, and recommended
thresholds that the observer FMU itself confirms give no false alarm on the no-contact runs."""

import math
import os
import signal
import sys
import time
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))
import campaign  # noqa: E402

SEED, N = 1, 12  # 12 short scenarios; 3 of them without contact (one with an unknown payload)


@pytest.fixture(scope="module")
def serial():
    rows, seconds = campaign.run_serial(campaign.scenarios(N, SEED), progress=False)
    return rows


@pytest.fixture(scope="module")
def cluster():
    cl, client = campaign.local_cluster(2)
    yield cl, client
    client.close()
    cl.close()


def table_text(rows, path):
    campaign.write_table(path, rows)
    return Path(path).read_text()


def test_sampling_is_deterministic_and_independent_of_the_campaign_size():
    a = campaign.scenarios(N, SEED)
    assert a == campaign.scenarios(N, SEED)
    assert campaign.scenarios(5, SEED, start=7) == a[7:12]
    assert campaign.sample(3, SEED) == a[3]
    assert campaign.scenarios(N, SEED + 1) != a
    big = campaign.scenarios(400, 9)
    for p in big:
        assert 0 <= p["payload_mass"] <= campaign.RATED_PAYLOAD
        assert p["contact_joint"] in range(7) and p["ctl_inertia"] in (0, 1) and p["obs_inertia"] in (0, 1)
        assert 0.3 <= p["contact_onset"] <= 0.8 and 0.05 <= p["contact_duration"] <= 0.3
        m = abs(p["contact_magnitude"])
        assert m == 0 if p["contact_joint"] == 0 else (2 <= m <= 40 if p["contact_joint"] <= 3 else 0.2 <= m <= 4)
    joints = np.bincount([p["contact_joint"] for p in big], minlength=7)
    assert 0.15 < joints[0] / len(big) < 0.35 and np.all(joints[1:] > 25), joints
    assert 0.4 < np.mean([p["payload_known"] for p in big]) < 0.6


def test_the_native_fmu_and_the_five_fmu_chain_give_the_same_table(serial, tmp_path):
    """Each scenario on UR10e_CollisionExperiment (the default engine) and on the five-FMU loop of
    examples/chain.py: byte-identical tables."""
    rows = [campaign.simulate(p, engine="chain")[0] for p in campaign.scenarios(N, SEED)]
    assert table_text(rows, tmp_path / "chain.csv") == table_text(serial, tmp_path / "native.csv")


def test_serial_and_two_worker_cluster_by_address_give_the_same_table(serial, cluster, tmp_path):
    cl, _ = cluster
    rows, rec = campaign.main(["--scenarios", str(N), "--seed", str(SEED), "--scheduler", cl.scheduler_address,
                               "--out", str(tmp_path), "--no-progress", "--batch", "2"])
    assert len(rows) == N and [r["index"] for r in rows] == list(range(N))
    assert table_text(rows, tmp_path / "a.csv") == table_text(serial, tmp_path / "b.csv")
    # the table read back is the table written
    assert table_text(campaign.read_table(tmp_path / "campaign_results.csv"), tmp_path / "c.csv") == \
        table_text(serial, tmp_path / "b.csv")
    for name in ("campaign_roc.png", "campaign_delay.png", "campaign_floor.png"):
        assert (tmp_path / name).stat().st_size > 10_000
    text = (tmp_path / "campaign_thresholds.md").read_text()
    assert "recommended threshold" in text and "scenarios/s" in text


def test_a_worker_killed_mid_campaign_loses_and_duplicates_nothing(serial, cluster, tmp_path):
    cl, client = cluster
    killed = {}

    def kill_one(done, client):
        if killed or done < 3:
            return
        processing = client.processing()
        pids = client.run(os.getpid)
        busy = [w for w, keys in processing.items() if keys] or list(pids)
        killed.update(worker=busy[0], pid=pids[busy[0]], done=done, running=len(processing[busy[0]]))
        os.kill(pids[busy[0]], signal.SIGKILL)

    params = campaign.scenarios(N, SEED)
    rows, seconds = campaign.run_dask(params, client, progress=False, on_result=kill_one)
    assert killed and killed["done"] < N and killed["running"] >= 1, killed
    assert sorted(seconds) == list(range(N))
    assert [r["index"] for r in rows] == list(range(N))
    assert table_text(rows, tmp_path / "a.csv") == table_text(serial, tmp_path / "b.csv")
    # the nanny brought a new worker process back
    deadline = time.time() + 30
    while time.time() < deadline and len(client.scheduler_info()["workers"]) < 2:
        time.sleep(0.2)
    pids = client.run(os.getpid)
    assert len(pids) == 2 and killed["pid"] not in pids.values()


@pytest.mark.parametrize("group", list(campaign.GROUPS))
def test_recommended_thresholds_give_no_false_alarm_on_the_no_contact_runs(serial, group):
    where = campaign.GROUPS[group]
    thr, idx, floor = campaign.recommend(serial, 1.5, where)
    assert np.all(thr >= 1.5 * floor) and np.all(thr <= 1.5 * 2 ** 0.5 * floor * (1 + 1e-9))
    a = campaign.assess(serial, thr, idx, where)
    assert a["no_contact_runs"] >= 1 and a["false_alarm_runs"] == 0
    print(f"\n{group}: thresholds {np.round(thr, 4)}, detection {a['detected']}/{a['assessed']}, "
          f"median delay {1e3 * a['delay_median']:.0f} ms")
    # The observer FMU itself, with these thresholds, raises no alarm on the no-contact runs ...
    alarms, runs = campaign.verify_no_false_alarm(serial, thr, where)
    assert runs == a["no_contact_runs"] and alarms == 0
    # ... and does at half the largest residual of those runs: the check is live.
    quiet = [r for r in serial if not r["contact_joint"] and (where is None or where(r))]
    half = 0.5 * np.array([max(r[f"floor_{j}"] for r in quiet) for j in range(1, 7)])
    alarms, _ = campaign.verify_no_false_alarm(serial, half, where)
    assert alarms > 0


def test_first_alarm_per_scale_matches_the_observer_fmu(serial):
    """The table's first alarm (time, joint) at a candidate scale is what the observer FMU
    reports with those thresholds."""
    row = next(r for r in serial if r["contact_joint"] and r["payload_known"])
    import chain
    s = int(np.searchsorted(campaign.SCALES, 1.0))  # the default thresholds
    p = {k: row[k] for k in campaign.PARAMS}
    log = chain.run(campaign.setup_of(p, campaign.SCALES[s] * chain.DEFAULT_THRESHOLD), full=True)
    t = log["t"]
    window = (t >= p["contact_onset"]) & (t < p["contact_onset"] + p["contact_duration"] + campaign.AFTER)
    hit = np.flatnonzero(window & log["collision"])
    if math.isnan(row[f"alarm_t_{s}"]):
        assert hit.size == 0
    else:
        assert t[hit[0]] == row[f"alarm_t_{s}"] and log["collision_joint"][hit[0]] == row[f"alarm_joint_{s}"]
    assert row[f"false_alarms_{s}"] == int(np.sum(~window & log["collision"]))
