"""Where the models' tasks run: the runner's own threads (--jobs N), or a Dask cluster
(--scheduler tcp://HOST:PORT), one task per model. Either way each finished task reaches
`on_result(job, result)` in the runner's process, as it finishes.

On Dask this package goes to the scheduler and every worker, present and future, as one zip (a
plugin under a fixed name, so a later run replaces it), so a worker needs Python with dask and
distributed, csgeval, meshdiff, openscad and Xvfb at the paths the runner names, and the
corpus, either at the same path (a shared filesystem, the default) or in the task itself
(--inputs packaged). A worker that dies mid-model makes the scheduler run its task again on
another worker; a model that kills every worker it runs on (distributed.scheduler.allowed-failures
times, 3 by default) comes back as a `crash` row, never as a lost model.
"""

import concurrent.futures
import tempfile
import uuid
import zipfile
from pathlib import Path

from . import evaluate

PACKAGE = Path(__file__).resolve().parent
PLUGIN = "csgeval-regression-code"


def run_local(jobs, settings, threads, on_result):
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, threads)) as pool:
        futures = {pool.submit(evaluate.evaluate, job, settings): job for job in jobs}
        for f in concurrent.futures.as_completed(futures):
            on_result(futures[f], f.result())


def lost_row(job, status, note):
    """The row of a model whose task itself failed on the cluster."""
    model = job["model"]
    ref = model.get("ref") or {"status": "unknown"}
    row = evaluate.new_row(model, ref)
    row.update(status=status, note=note)
    return {"row": row, "pictures": {}}


def ship_package(client):
    """This package as a zip on the scheduler and the workers (and on each worker that joins or
    restarts later: worker plugins are replayed)."""
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / (PACKAGE.name + ".zip")
        with zipfile.ZipFile(archive, "w") as z:
            for source in sorted(PACKAGE.glob("*.py")):
                z.write(source, f"{PACKAGE.name}/{source.name}")
        client.register_plugin(SchedulerUploadFile(str(archive)), name=PLUGIN)
        client.register_plugin(UploadFile(str(archive)), name=PLUGIN)


def run_dask(jobs, settings, scheduler, on_result, connect_timeout=30):
    from distributed import Client, as_completed
    from distributed.scheduler import KilledWorker

    run = uuid.uuid4().hex[:8]
    try:
        client = Client(scheduler, timeout=connect_timeout)
    except OSError as e:
        raise SystemExit(f"run: cannot reach the Dask scheduler at {scheduler}: {e}")
    with client:
        ship_package(client)
        futures = {client.submit(evaluate.evaluate, job, settings, key=f"thingicsg-{run}-{job['model']['csg']}",
                                 pure=False): job for job in jobs}
        for f in as_completed(futures):
            job = futures[f]
            try:
                result = f.result()
            except KilledWorker as e:
                result = lost_row(job, "crash", f"every Dask worker that ran it died ({e})")
            except Exception as e:  # the task's own errors come back as rows; this is the cluster's
                result = lost_row(job, "error", f"Dask: {type(e).__name__}: {e}")
            on_result(job, result)
            f.release()
