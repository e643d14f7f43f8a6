# seaprop-server configuration (YAML). Every key is optional; flags given on
# the command line override the file (seaprop-server --help lists them).
listen: 127.0.0.1:50051      # host:port; a non-loopback address needs TLS or allow_insecure
allow_insecure: false        # allow plain text on a non-loopback address
tls:
  cert: ""                   # PEM certificate path (TLS when cert and key are set)
  key: ""                    # PEM private key path
log_level: info              # trace | debug | info | warn | error
storage:
  path: /var/lib/seaprop/seaprop.db
  synchronous: FULL          # FULL: every acknowledged batch survives power loss.
                             # NORMAL: survives a process crash (kill -9), may lose
                             # the last commits on power loss.
  readers: 4                 # reader connections (WAL allows reads during writes)
  max_page_count: 0          # cap of the database file in 64 KiB pages (0 = none);
                             # beyond it writes fail RESOURCE_EXHAUSTED as on a full
                             # disk, workers keep their samples and retry
metrics:
  listen: ""                 # host:port of a Prometheus endpoint (GET /metrics, plain HTTP,
                             # no token), e.g. 127.0.0.1:9464; "" = off. A non-loopback
                             # address needs allow_insecure (docs/architecture.md, Metrics)
http:
  listen: ""                 # host:port of the web monitor (runs, live charts, studies;
                             # docs/web-monitor.md), e.g. 127.0.0.1:8080; "" = off. HTTPS
                             # with tls.cert/tls.key; plain HTTP off loopback needs allow_insecure
  session_ttl_s: 43200       # a browser login lasts this long (60 .. 2592000)
  chartjs: /usr/share/javascript/chart.js/chart.min.js   # Debian's libjs-chart.js
queue:
  lease_ms: 15000            # a lease expires this long after the last heartbeat
  heartbeat_interval_ms: 3000
  reaper_interval_ms: 1000   # how often expired leases are re-queued
  default_max_attempts: 3
limits:                      # exceeding one gives RESOURCE_EXHAUSTED naming limits.<key>
  case_bytes: 1048576        # serialized case
  artifact_bytes: 33554432   # uploaded artifact (must be < message_bytes)
  batch_samples: 20000       # rows per pushed batch
  channels: 256              # channels per run
  message_bytes: 67108864    # gRPC max receive/send message size
  series_points: 200000      # GetSeries rows per call
  default_page_size: 50
  max_page_size: 1000
  study_runs: 200            # runs per study (and per CompareRuns)
  checkpoint_bytes: 16777216
  watchers_per_run: 64
  acquire_wait_ms: 30000     # long-poll cap of AcquireJob
  summary_bytes: 4194304
  watcher_buffer_rows: 8192  # live rows buffered per watcher before it falls back to the database
  table_metrics: 500         # columns of a study / compare table
  overrides: 64              # per run
  labels: 32                 # per run
  log_bytes: 1048576         # kept of each attempt's solver log (its last bytes; seaprop logs)
  log_chunk_bytes: 262144    # per AppendLog from a worker
  http_sessions: 1000        # web monitor: rows of the session table (the oldest go first)
  http_sse_clients: 64       # web monitor: live streams open at once, over all runs
  http_body_bytes: 4096      # web monitor: request body (the login form)
