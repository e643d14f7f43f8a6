# seaprop-worker configuration (seaprop-worker --config /etc/seaprop/worker.yaml).
# Every key is also a flag (--server, --batch-samples, ...); flags win.

server: 127.0.0.1:50051             # host:port of seaprop-server (here: the one on this host)
token_file: /etc/seaprop/worker.token  # a token made with `seaprop-server token create --role worker`
# token: sp_...                     # or inline (token_file is preferred)
tls: false                          # true when the server has tls.cert/tls.key
# ca_file: /etc/ssl/certs/seaprop-ca.pem

name: ""                            # worker id on runs; default hostname-pid
concurrency: 2                      # runs at the same time (one engine thread each)
models: []                          # empty = every model a backend runs (ad, blade)
backends: []                        # builtin, openfoam; empty = builtin, and openfoam when OpenFOAM is found

batch_samples: 1000                 # send a batch at this many samples ...
batch_max_ms: 200                   # ... or when its oldest sample is this old
max_in_flight_batches: 32           # unacknowledged batches before the engine waits
heartbeat_ms: 0                     # 0 = the interval the server suggests with the lease
checkpoint_interval_s: 10           # wall seconds between engine checkpoints
checkpoint_samples: 0               # also every N samples (0 = off)

acquire_wait_ms: 10000              # long-poll budget per AcquireJob
backoff_initial_ms: 100             # reconnect delay while the server is down, doubling ...
backoff_max_ms: 5000                # ... up to this

log_level: info

# Hull STLs fetched from the server, kept by sha256 (checked on every use);
# default $TMPDIR/seaprop-worker-artifacts.
artifact_cache_dir: /var/cache/seaprop-worker

# The openfoam backend (README "Running CFD jobs"): runs submitted with
# --backend openfoam go only to workers that offer it with enough ranks.
openfoam_dir: ""                    # WM_PROJECT_DIR; "" = the environment's, else /usr/share/openfoam
openfoam_max_ranks: 1               # MPI ranks one run may use (mpirun -np); the queue holds bigger runs back
openfoam_mpirun_args: []            # after `mpirun -np N`, e.g. [--hostfile, /etc/seaprop/hosts]
openfoam_scratch_dir: /var/lib/seaprop-worker/cases  # each attempt's case: run-<id>-attempt-<n>
openfoam_keep_cases: false          # keep finished case directories (else removed at the attempt's end)
openfoam_plugin: ""                 # the actuatorDiskPropeller .so; "" = the built or installed one
# A run's restart state (its latest written time, compressed) is a checkpoint
# on the server up to this size (keep it below the server's
# limits.checkpoint_bytes); larger ones go to openfoam_checkpoint_dir, which
# every worker must read (NFS, ...). With neither, a run taken over by another
# worker starts again from step 0.
openfoam_checkpoint_max_bytes: 15728640
openfoam_checkpoint_dir: ""
