#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets (fuzz/corpus/<target>/).

The seeds are small real inputs (the examples/ cases, facets of the Wigley
hull in data/geometry) and edge cases, made reproducibly from the sources;
the service seeds are requests in protobuf text format (first byte 0x80 | rpc,
fuzz/service_request.h) and the same in binary, encoded with `protoc
--encode`. Reproducers of fixed crashes are kept beside them under their own
names (regression-*) and are not rewritten by this script.

Usage: python3 fuzz/make_seeds.py   (from the repository root)
"""
import gzip
import hashlib
import os
import re
import struct
import subprocess
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "fuzz", "corpus")


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def example(name):
    with open(os.path.join(ROOT, "examples", name)) as f:
        return f.read()


# --- case_loader: YAML and JSON text -------------------------------------
def case_loader():
    for name in ["dtc_calm.yaml", "dtc_waves_case1.yaml", "propeller_open_water.yaml", "wave_tank.yaml",
                 "teu14000_sea_state.yaml"]:
        text = example(name)
        # Comments trimmed: the fuzzer mutates the structure, not the prose.
        write("case_loader", name, "\n".join(l for l in text.splitlines() if not l.lstrip().startswith("#")) + "\n")
    import json
    write("case_loader", "dtc_calm.json", json.dumps(yaml.safe_load(example("dtc_calm.yaml"))))
    edge = {
        "empty.yaml": "",
        "null.yaml": "~\n",
        "scalar.yaml": "42\n",
        "sequence.yaml": "- a\n- b\n",
        "two_documents.yaml": "name: a\n---\nname: b\n",
        "unknown_key.yaml": "nmae: x\nhull: {lpp_m: 1}\n",
        "duplicate_key.yaml": "name: a\nname: b\n",
        "oneof_twice.yaml": "environment: {calm: {}, regular: {height_m: 1}}\n",
        "alias.yaml": "hull: &h {lpp_m: 5.5, beam_m: 0.8}\npropeller: *h\n",
        "alias_bomb.yaml": "a: &a [x, x, x, x]\nb: &b [*a, *a, *a, *a]\nc: &c [*b, *b, *b, *b]\nd: [*c, *c, *c, *c]\n",
        "deep.yaml": "hull: " + "[" * 40 + "]" * 40 + "\n",
        "nonfinite.yaml": "hull: {lpp_m: .inf, beam_m: .nan}\n",
        "fraction_int.yaml": "propeller: {blade_count: 4.5}\n",
        "big_int.yaml": "propeller: {blade_count: 99999999999999999999}\n",
        "enum_alias.yaml": "model: {kind: blade}\noperation: {surge: free}\n",
        "camel_case.yaml": "hull: {lppM: 5.5, scaleRatio: 63.65}\n",
        "tabs.json": '{"name":\t"x",\n "hull": {"lpp_m": 1e2}}\n',
        "utf8.yaml": "name: b\u00e5t\ndescription: \u6d77\n",
        "latin1.yaml": b"name: b\xe5t\n",
        "control_byte.yaml": b"name: a\x01\n",
    }
    for name, text in edge.items():
        write("case_loader", name, text)


# --- case_overrides: one override per line --------------------------------
def case_overrides():
    seeds = {
        "scalar": "operation.froude_number=0.2",
        "oneof_member": "operation.speed_mps=1.6",
        "repeated": "propeller.open_water.table.kt=0.5,0.4,0.3\npropeller.open_water.table.kq=0.07,0.06,0.05\n"
                    "propeller.open_water.table.advance_ratio=0,0.5,1",
        "empty_list": "hull.resistance.table.speed_mps=",
        "select_message": "environment.regular={}\nenvironment.regular.height_m=0.1\n"
                          "environment.regular.wavelength_over_lpp=1.0",
        "clear": "hull.wetted_surface_m2=",
        "enum": "model.kind=blade\npropeller.rotation=LEFT_HANDED",
        "camel": "operation.froudeNumber=0.139",
        "unknown": "environment.regular.wavelenght_over_lpp=1",
        "not_message": "hull.lpp_m.x=1",
        "no_equals": "hull.lpp_m",
        "empty_name": "hull..lpp_m=1",
        "message_value": "environment.calm=1",
        "int_range": "propeller.blade_count=3000000000",
        "nonfinite": "hull.lpp_m=inf\nhull.beam_m=nan",
        "sweep": "numerics.time_step_s=0.002\nmodel.actuator_disk.radial_cells=20\nmodel.kind=blade\n"
                 "model.blade_resolved.strips_per_blade=12",
        "irregular": "environment.irregular={}\nenvironment.irregular.significant_height_m=0.1\n"
                     "environment.irregular.peak_period_s=1.5\nenvironment.irregular.component_count=50",
        "offsets": "motions.geometry.offsets.station_x_m=0,2.5,5\nmotions.geometry.offsets.waterline_z_m=0,0.2,0.4\n"
                   "motions.geometry.offsets.half_breadth_m=0,0,0,0.3,0.4,0.4,0,0,0\n"
                   "motions.geometry.offsets.scale_ratio=63.65",
    }
    for name, text in seeds.items():
        write("case_overrides", name, text + "\n")


# --- stl_reader: form byte + content --------------------------------------
def ascii_facets(n, dx=0.0):
    out = ["solid fuzz"]
    for i in range(n):
        x = dx + i
        out += ["  facet normal 0 0 1", "    outer loop", f"      vertex {x} 0 0", f"      vertex {x + 1} 0 0",
                f"      vertex {x} 1 0", "    endloop", "  endfacet"]
    out.append("endsolid fuzz")
    return "\n".join(out) + "\n"


def binary_stl(triangles, header=b"binary"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(triangles))
    for t in triangles:
        out += struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in t) + b"\0\0"
    return out


def stl_reader():
    tri = [((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((1, 0, 0), (1, 1, 0), (0, 1, 0))]
    with gzip.open(os.path.join(ROOT, "data", "geometry", "wigley.stl.gz"), "rt") as f:
        wigley = f.read()
    # The Wigley hull's first facets, as the file writes them.
    facets = wigley.split("endfacet")
    wigley_head = "endfacet".join(facets[:6]) + "endfacet\nendsolid wigley\n"
    seeds = {
        "ascii_one": b"\0" + ascii_facets(1).encode(),
        "ascii_two_solids": b"\0" + (ascii_facets(1) + ascii_facets(1, 5)).encode(),
        "ascii_wigley": b"\0" + wigley_head.encode(),
        "ascii_gzip_here": b"\1" + ascii_facets(3).encode(),
        "ascii_gzip_pieces": b"\2\7" + wigley_head.encode(),
        "binary_two": b"\0" + binary_stl(tri),
        "binary_solid_header": b"\0" + binary_stl(tri, b"solid but binary"),
        "binary_gzip_here": b"\1" + binary_stl(tri),
        "binary_truncated": b"\0" + binary_stl(tri)[:-7],
        "binary_count_large": b"\0" + binary_stl(tri)[:80] + struct.pack("<I", 0xFFFFFFFF) + binary_stl(tri)[84:],
        "gzip_file": b"\0" + gzip.compress(ascii_facets(2).encode(), mtime=0),
        "gzip_two_members": b"\0" + gzip.compress(b"solid a\n", mtime=0) + gzip.compress(ascii_facets(1)[8:].encode(), mtime=0),
        "gzip_truncated": b"\0" + gzip.compress(ascii_facets(2).encode(), mtime=0)[:-10],
        "ascii_bad_vertex": b"\0" + ascii_facets(1).replace("vertex 1 0 0", "vertex 1 nan 0").encode(),
        "ascii_four_vertices": b"\0" + ascii_facets(1).replace("    endloop", "      vertex 0 0 1\n    endloop").encode(),
        "empty": b"\0",
    }
    for name, data in seeds.items():
        write("stl_reader", name, data)


# --- offsets_table: counts, encoding, values ------------------------------
def offsets_table():
    # Encoding byte: bit 0 raw doubles, bit 1 no fairing (fuzz/offsets_table_fuzzer.cc).
    def quantized(ns, nw, xs, zs, ys, linear=False):
        return bytes([ns - 2, nw - 2, 2 if linear else 0] + xs + zs + ys)
    def raw(ns, nw, xs, zs, ys, linear=False):
        return bytes([ns - 2, nw - 2, 3 if linear else 1]) + b"".join(struct.pack("<d", v) for v in xs + zs + ys)
    seeds = {
        # 3 stations x 3 waterlines: a pointed bow and stern, beam amidships.
        "quantized_3x3": quantized(3, 3, [128, 40, 40], [128, 3, 3], [0, 0, 0, 5, 8, 8, 0, 0, 0]),
        "quantized_transom": quantized(3, 2, [128, 40, 40], [128, 4], [6, 6, 8, 8, 0, 0]),
        "quantized_two_lobes": quantized(3, 4, [128, 40, 40], [128, 2, 2, 2], [0, 0, 0, 0, 4, 0, 4, 4, 0, 0, 0, 0]),
        "quantized_nan": quantized(2, 2, [128, 40], [128, 4], [255, 4, 4, 4]),
        "quantized_negative": quantized(2, 2, [128, 40], [128, 4], [254, 4, 4, 4]),
        "quantized_repeated_station": quantized(3, 2, [128, 0, 40], [128, 4], [4, 4, 4, 4, 4, 4]),
        "quantized_all_zero": quantized(2, 2, [128, 40], [128, 4], [0, 0, 0, 0]),
        "raw_wigley_like": raw(5, 3, [0.0, 1.25, 2.5, 3.75, 5.0], [0.0, 0.15, 0.3],
                               [0, 0, 0, 0.1, 0.2, 0.25, 0.15, 0.3, 0.35, 0.1, 0.2, 0.25, 0, 0, 0]),
        "raw_tiny_spacing": raw(2, 2, [0.0, 1e-300], [0.0, 1.0], [1.0, 1.0, 1.0, 1.0]),
        "raw_huge": raw(2, 2, [-1e300, 1e300], [0.0, 1e300], [1e300, 1.0, 1.0, 1.0]),
        "linear_3x3": quantized(3, 3, [128, 40, 40], [128, 3, 3], [0, 0, 0, 5, 8, 8, 0, 0, 0], linear=True),
        "linear_two_lobes": quantized(3, 4, [128, 40, 40], [128, 2, 2, 2], [0, 0, 0, 0, 4, 0, 4, 4, 0, 0, 0, 0],
                                      linear=True),
        "linear_raw_wigley_like": raw(5, 3, [0.0, 1.25, 2.5, 3.75, 5.0], [0.0, 0.15, 0.3],
                                      [0, 0, 0, 0.1, 0.2, 0.25, 0.15, 0.3, 0.35, 0.1, 0.2, 0.25, 0, 0, 0], linear=True),
    }
    for name, data in seeds.items():
        write("offsets_table", name, data)


# --- series_csv ----------------------------------------------------------
def series_csv():
    seeds = {
        "two_channels.csv": "t_s,thrust_N,torque_Nm\n0,10.5,0.25\n0.01,10.6,0.26\n0.02,10.4,0.24\n",
        "units.csv": "t_s,n_rps,x_m,pitch_rad,q_radps,P_W,u_mps,dt_s,ratio\n0,1,2,3,4,5,6,7,8\n",
        "header_only.csv": "t_s,thrust_N\n",
        "no_channels.csv": "t_s\n0\n1\n",
        "blank_lines.csv": "t_s,a\n\n0,1\n\n1,2\n",
        "short_row.csv": "t_s,a,b\n0,1\n",
        "long_row.csv": "t_s,a\n0,1,2\n",
        "trailing_junk.csv": "t_s,a\n0,1x\n",
        "crlf.csv": "t_s,a\r\n0,1\r\n",
        "exponents.csv": "t_s,a\n1e-3,-2.5E+10\ninf,nan\n",
        "bad_header.csv": "time,a\n0,1\n",
        "empty_columns.csv": "t_s,,a,\n0,1\n",
    }
    for name, text in seeds.items():
        write("series_csv", name, text)


# --- services: requests in text format and binary -------------------------
ENUM_PREFIX = {"kind": "MODEL_KIND_"}


def text_value(key, v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if re.fullmatch(r"[A-Z][A-Z0-9_]+", str(v)):
        return ENUM_PREFIX.get(key, "") + str(v)
    return '"' + str(v).replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_text(d, indent=""):
    out = []
    for k, v in d.items():
        if isinstance(v, dict):
            out.append(f"{indent}{k} {{\n{to_text(v, indent + '  ')}{indent}}}\n")
        elif isinstance(v, list):
            out.append(f"{indent}{k}: [{', '.join(text_value(k, x) for x in v)}]\n")
        elif v is None:
            out.append(f"{indent}{k} {{}}\n")
        else:
            out.append(f"{indent}{k}: {text_value(k, v)}\n")
    return "".join(out)


def case_spec_text(name, rename=None):
    spec = yaml.safe_load(example(name))
    stl = spec.get("motions", {}).get("geometry", {}).get("stl")
    if stl and "path" in stl:
        path = os.path.normpath(os.path.join(ROOT, "examples", stl.pop("path")))
        with open(path, "rb") as f:
            stl["artifact_sha256"] = hashlib.sha256(f.read()).hexdigest()
    if rename:
        spec["name"] = rename
    return to_text(spec, "  ")


def encode(message_type, text):
    protos = ["seaprop/v1/case_service.proto", "seaprop/v1/run_service.proto", "seaprop/v1/worker_service.proto"]
    return subprocess.run(["protoc", "--encode=" + message_type, "-I", os.path.join(ROOT, "proto"), *protos],
                          input=text.encode(), capture_output=True, check=True).stdout


def service(target, rpcs, seeds):
    for name, (rpc, message_type, text) in seeds.items():
        index = rpcs.index(rpc)
        write(target, name + ".txt", bytes([0x80 | index]) + text.encode())
        write(target, name + ".bin", bytes([index]) + encode("seaprop.v1." + message_type, text))


def case_service():
    rpcs = ["CreateCase", "UpdateCase", "GetCase", "ListCases", "UploadArtifact", "GetArtifact"]
    with open(os.path.join(ROOT, "data", "geometry", "DTC-scaled.stl.gz"), "rb") as f:
        dtc_sha = hashlib.sha256(f.read()).hexdigest()
    service("case_service", rpcs, {
        "create_open_water": ("CreateCase", "CreateCaseRequest",
                              "spec {\n" + case_spec_text("propeller_open_water.yaml", "fuzz-ow") + "}\n"),
        "create_dtc_artifact": ("CreateCase", "CreateCaseRequest",
                                "spec {\n" + case_spec_text("dtc_calm.yaml", "fuzz-dtc") + "}\n"),
        "update_case_1": ("UpdateCase", "UpdateCaseRequest",
                          "case_id: 1\nspec {\n" + case_spec_text("dtc_waves_case1.yaml") + "}\n"),
        "update_path": ("UpdateCase", "UpdateCaseRequest",
                        "case_id: 1\nspec {\n" + case_spec_text("dtc_calm.yaml").replace(
                            'artifact_sha256: "' + dtc_sha + '"', 'path: "/etc/passwd"') + "}\n"),
        "get_by_id": ("GetCase", "GetCaseRequest", "case_id: 1\nrevision: 1\n"),
        "get_by_name": ("GetCase", "GetCaseRequest", 'name: "dtc-calm-fn0139"\n'),
        "list": ("ListCases", "ListCasesRequest", 'page_size: 2\nname_prefix: "dtc"\n'),
        "list_token": ("ListCases", "ListCasesRequest", 'page_token: "2"\n'),
        "upload": ("UploadArtifact", "UploadArtifactRequest", 'content: "solid x\\nendsolid x\\n"\nmedia_type: "model/stl"\n'),
        "upload_expected": ("UploadArtifact", "UploadArtifactRequest", 'content: "abc"\nexpected_sha256: "'
                            + hashlib.sha256(b"abc").hexdigest() + '"\n'),
        "get_artifact": ("GetArtifact", "GetArtifactRequest", 'sha256: "' + dtc_sha + '"\n'),
    })


def run_service():
    rpcs = ["SubmitRun", "SubmitStudy", "GetRun", "ListRuns", "CancelRun", "GetSeries", "GetSummary", "GetLog",
            "CompareRuns", "GetStudy"]
    service("run_service", rpcs, {
        "submit": ("SubmitRun", "SubmitRunRequest", 'case_id: 1\noverrides: "operation.froude_number=0.2"\n'
                   'labels { key: "series" value: "a" }\npriority: 5\nmax_attempts: 2\n'),
        "submit_blade": ("SubmitRun", "SubmitRunRequest", "case_id: 1\nmodel: MODEL_KIND_BLADE_RESOLVED\n"),
        "submit_openfoam": ("SubmitRun", "SubmitRunRequest", 'case_id: 1\nbackend { name: "openfoam" mesh: "fine" ranks: 4 }\n'),
        "submit_bad_override": ("SubmitRun", "SubmitRunRequest", 'case_id: 1\noverrides: "hull.lpp_m=-1"\n'),
        "study_field": ("SubmitStudy", "SubmitStudyRequest", 'case_id: 1\nname: "dt"\nfield { field_path: '
                        '"numerics.time_step_s" values: "0.004" values: "0.002" values: "0.001" }\n'),
        "study_models": ("SubmitStudy", "SubmitStudyRequest", "case_id: 1\nmodels { models: MODEL_KIND_ACTUATOR_DISK "
                         "models: MODEL_KIND_BLADE_RESOLVED }\n"),
        "study_mesh": ("SubmitStudy", "SubmitStudyRequest", 'case_id: 1\nfield { field_path: "backend.mesh" values: "coarse" }\n'
                       'backend { name: "openfoam" }\n'),
        "get_run": ("GetRun", "GetRunRequest", "run_id: 1\n"),
        "list_runs": ("ListRuns", "ListRunsRequest", 'case_id: 1\nstate: RUNNING\nlabels: "series=a"\n'
                      "created_after { seconds: 1 }\npage_size: 3\n"),
        "cancel": ("CancelRun", "CancelRunRequest", "run_id: 2\n"),
        "series_raw": ("GetSeries", "GetSeriesRequest", 'run_id: 1\nchannels: "thrust"\nfrom_step: 3\n'),
        "series_decimated": ("GetSeries", "GetSeriesRequest", "run_id: 1\nt_start_s: 0.02\nt_end_s: 0.08\nmax_points: 3\n"),
        "summary": ("GetSummary", "GetSummaryRequest", "run_id: 1\n"),
        "log": ("GetLog", "GetLogRequest", "run_id: 1\nfrom_offset: 2\nmax_bytes: 10\n"),
        "compare": ("CompareRuns", "CompareRunsRequest", "run_ids: [1, 2, 1]\n"),
        "study": ("GetStudy", "GetStudyRequest", "study_id: 1\n"),
    })


def worker_service():
    rpcs = ["AcquireJob", "Heartbeat", "PushSamples", "SaveCheckpoint", "AppendLog", "CompleteJob", "FailJob"]
    batch = ('batch { lease_id: "lease" first_step: 10 channel_count: 2 times_s: [0.1, 0.11] '
             "values: [110, -15, 111, -16] }\n")
    service("worker_service", rpcs, {
        "acquire": ("AcquireJob", "AcquireJobRequest", 'worker_id: "w1"\nmodels: "ad"\nphysics_version: 2\n'
                    'engine_version: "fuzz physics 2"\n'),
        "acquire_backends": ("AcquireJob", "AcquireJobRequest", 'worker_id: "w2"\nphysics_version: 1\nbackends { name: '
                             '"openfoam" models: "ad" max_ranks: 8 }\nbackends { name: "builtin" models: "blade" max_ranks: 1 }\n'),
        "heartbeat": ("Heartbeat", "HeartbeatRequest", 'lease_id: "lease"\nsim_time_s: 0.1\n'),
        "push": ("PushSamples", "PushSamplesRequest", batch + 'channels { name: "thrust" unit: "N" }\n'
                 'channels { name: "torque" unit: "Nm" }\n'),
        "push_overlap": ("PushSamples", "PushSamplesRequest", batch.replace("first_step: 10", "first_step: 8")
                         + 'channels { name: "thrust" unit: "N" }\nchannels { name: "torque" unit: "Nm" }\n'),
        "push_other_channels": ("PushSamples", "PushSamplesRequest", batch + 'channels { name: "x" }\n'),
        "checkpoint": ("SaveCheckpoint", "SaveCheckpointRequest", 'lease_id: "lease"\ncheckpoint { step: 5 blob: "state" }\n'),
        "log": ("AppendLog", "AppendLogRequest", 'lease_id: "lease"\noffset: 0\ntext: "Time = 0.1\\n"\n'),
        "log_gap": ("AppendLog", "AppendLogRequest", 'lease_id: "lease"\noffset: 100\ntext: "later"\n'),
        "complete": ("CompleteJob", "CompleteJobRequest", 'lease_id: "lease"\nsummary_json: "{\\"channels\\": {}}"\nfinal_steps: 10\n'),
        "fail": ("FailJob", "FailJobRequest", 'lease_id: "lease"\nreason: "solver diverged"\nretryable: true\n'),
    })


# --- dictionaries: the words of each format -----------------------------
def case_words():
    with open(os.path.join(ROOT, "proto", "seaprop", "v1", "case.proto")) as f:
        proto = f.read()
    fields = re.findall(r"^\s*(?:optional |repeated )?[\w.]+ (\w+) = \d+;", proto, re.M)
    enums = re.findall(r"^\s*([A-Z][A-Z0-9_]+) = \d+;", proto, re.M)
    return sorted(set(fields)), sorted(set(enums))


def write_dict(name, entries):
    def quoted(e):  # libFuzzer's dictionary syntax: "...", \\ \" and \xNN escapes
        return "".join("\\" + c if c in '\\"' else c if 0x20 <= ord(c) < 0x7f else "\\x%02x" % ord(c) for c in e)
    with open(os.path.join(ROOT, "fuzz", name + ".dict"), "w") as f:
        f.write(f"# {name}_fuzzer: written by fuzz/make_seeds.py\n")
        for e in entries:
            f.write('"' + quoted(e) + '"\n')


def dictionaries():
    fields, enums = case_words()
    write_dict("case_loader", [f + ":" for f in fields] + enums + ["{}", "[", "]", "&a", "*a", "---", "~"])
    write_dict("case_overrides", [f + "=" for f in fields] + ["." + f for f in fields] + enums + ["{}", ","])
    write_dict("stl_reader", ["solid", "facet", "normal", "outer", "loop", "vertex", "endloop", "endfacet",
                              "endsolid", "\x1f\x8b"])
    write_dict("series_csv", ["t_s", "_N", "_Nm", "_rps", "_mps", "_W", "_m", "_rad", "_radps", "_s", "inf", "nan",
                              "e+308", ","])
    write_dict("worker_service", ['lease_id: "lease"', "lease"])


if __name__ == "__main__":
    dictionaries()
    case_loader()
    case_overrides()
    stl_reader()
    offsets_table()
    series_csv()
    case_service()
    run_service()
    worker_service()
