"""Batch approximation of a folder of meshes, one task per asset, on a Dask cluster or locally.

Every mesh ``SRC/<name>.<ext>`` (.off .obj .stl .ply .gltf .glb, sorted by name) becomes
``DST/<name>.ssv.json`` with the bytes ``ssv approximate SRC -o DST`` writes with the same
options. Outputs are written atomically; a run is resumable: an asset whose output exists and
whose key (SHA-256 of the mesh bytes, the options and ssv.APPROXIMATION_VERSION, kept in
``DST/.ssv-batch/<name>.key``) is unchanged is skipped.
"""

import hashlib
import json
import os

_MESH_EXTENSIONS = (".off", ".obj", ".stl", ".ply", ".gltf", ".glb")
_KEY_FOLDER = ".ssv-batch"


def _list_meshes(src):
    names = sorted(
        e.name
        for e in os.scandir(src)
        if e.is_file() and os.path.splitext(e.name)[1].lower() in _MESH_EXTENSIONS
    )
    if not names:
        raise ValueError(
            f"{src}: folder has no mesh files (.off .obj .stl .ply .gltf .glb); nothing to do"
        )
    stems = {}
    for n in names:
        stem = os.path.splitext(n)[0]
        if stem in stems:
            raise ValueError(f"{n}: same output name {stem}.ssv.json as {stems[stem]}")
        stems[stem] = n
    return names


def _key(mesh_path, options):
    from ssv import APPROXIMATION_VERSION

    h = hashlib.sha256()
    with open(mesh_path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    h.update(json.dumps({"options": options, "version": APPROXIMATION_VERSION,
                         "source": mesh_path}, sort_keys=True).encode())
    return h.hexdigest()


def _write_atomic(path, text):
    tmp = f"{path}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def approximate_one(mesh_path, out_path, options):
    """Approximate one mesh into out_path unless its key is unchanged (the task of a batch).

    Returns a dict: mesh, output, status ("written", "skipped" or "failed"), error (one line or
    None), ssvs (count or None).
    """
    import ssv

    key_path = os.path.join(os.path.dirname(out_path) or ".", _KEY_FOLDER,
                            os.path.basename(out_path) + ".key")
    result = {"mesh": mesh_path, "output": out_path, "status": "failed", "error": None,
              "ssvs": None}
    try:
        key = _key(mesh_path, options)
        if os.path.exists(out_path) and os.path.exists(key_path):
            with open(key_path) as f:
                if f.read().strip() == key:
                    result["status"] = "skipped"
                    return result
        a = ssv.approximate(mesh_path, **options)
        a.save(out_path)
        os.makedirs(os.path.dirname(key_path), exist_ok=True)
        _write_atomic(key_path, key + "\n")
        result.update(status="written", ssvs=len(a))
    except (OSError, ValueError) as e:
        result["error"] = str(e)
    return result


def approximate_folder(src, dst, client=None, jobs=None, **options):
    """Approximate every mesh of folder `src` into `dst` (created), one task per asset.

    client: a dask.distributed Client (one task per mesh over its workers; `src` and `dst` must
    be the same paths on every worker, e.g. a shared file system), or None for local processes
    (`jobs` of them, default the number of cores).
    options: the keyword options of ssv.approximate (method, max_ssvs, level, ...; not progress).
    Returns one dict per mesh in name order (see approximate_one); failures do not stop the
    others. Raises OSError when `src` cannot be listed, ValueError when it has no meshes.
    """
    if "progress" in options:
        raise ValueError("approximate_folder: progress is not supported (tasks run elsewhere)")
    names = _list_meshes(src)
    os.makedirs(dst, exist_ok=True)
    meshes = [os.path.join(src, n) for n in names]
    outs = [os.path.join(dst, os.path.splitext(n)[0] + ".ssv.json") for n in names]
    opts = [dict(options)] * len(names)
    if client is not None:
        futures = client.map(approximate_one, meshes, outs, opts, pure=False)
        return client.gather(futures)
    import concurrent.futures
    import multiprocessing

    workers = jobs or os.cpu_count() or 1
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        return list(pool.map(approximate_one, meshes, outs, opts))
