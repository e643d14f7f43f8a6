#!/usr/bin/env bash
# The Debian package end to end on this machine (CI runs it after
# scripts/test.sh, reusing its build/): builds the .deb with cpack, installs
# it with apt-get (dependencies resolved as on a bare machine), checks the
# user, directories and token the maintainer scripts make, starts the server
# and the worker by their units' ExecStart lines run by hand as the seaprop
# user (as systemd would; CI has no systemd), runs the installed DTC example
# through the installed seaprop, stops both, removes the package (the data
# stay) and purges it, checking that it leaves nothing behind. Runs again on
# the same machine: a package left by an interrupted run is purged first.
# Needs root.
#   scripts/package-test.sh          # ~30 s after scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS=0
bash deploy/install-deps.sh >/dev/null
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DSEAPROP_BUILD_OPENFOAM=OFF >/dev/null
fi
cmake --build build -j"$(nproc)" --target package_contents >/dev/null
rm -f build/seaprop_*.deb
(cd build && cpack -G DEB >cpack.log 2>&1) || { cat build/cpack.log >&2; exit 1; }
deb=$(ls build/seaprop_*.deb)
echo "package-test: built $deb ($(du -h "$deb" | cut -f1)) in ${SECONDS} s"

fail() {
  echo "package-test: FAILED: $*" >&2
  exit 1
}
work=$(mktemp -d)
pids=()
passed=0
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "$passed" = 1 ]; then rm -rf "$work"; else echo "package-test: logs in $work" >&2; fi
}
trap cleanup EXIT

export DEBIAN_FRONTEND=noninteractive
if dpkg-query -W -f='${Status}' seaprop 2>/dev/null | grep -q installed; then
  echo "package-test: purging the seaprop package a previous run left"
  apt-get purge -y -qq seaprop >/dev/null
fi
apt-get install -y -qq "./$deb" >"$work/apt-install.log" 2>&1 || { cat "$work/apt-install.log" >&2; fail "apt-get install"; }
echo "package-test: installed $(dpkg-query -W -f='${Package} ${Version}, ${Installed-Size} KiB installed; Depends: ${Depends}' seaprop)"

# What the maintainer scripts made.
getent passwd seaprop >/dev/null || fail "no seaprop user"
for dir in /var/lib/seaprop /var/lib/seaprop-worker /var/cache/seaprop-worker; do
  [ "$(stat -c %U:%G "$dir")" = seaprop:seaprop ] || fail "$dir is not seaprop's"
done
[ "$(stat -c %a:%U /etc/seaprop/worker.token)" = 600:seaprop ] || fail "/etc/seaprop/worker.token is not 0600 seaprop"
[ "$(dpkg-query -W -f='${Conffiles}' seaprop | grep -c /etc/seaprop/)" = 2 ] || fail "the configs are not conffiles"
bash -c 'source /usr/share/bash-completion/completions/seaprop && complete -p seaprop' >/dev/null ||
  fail "the bash completion does not load"
zcat /usr/share/man/man1/seaprop.1.gz | grep -q 'seaprop submit' || fail "seaprop(1) lacks the commands' examples"

# The units' command lines, run as systemd would: as the seaprop user, from /.
exec_start() {
  local line
  line=$(sed -n 's/^ExecStart=//p' "/lib/systemd/system/$1.service")
  case "$line" in /usr/bin/*) ;; *) fail "$1.service: ExecStart=$line is not a /usr/bin program" ;; esac
  case "$line" in *[\"\'%\$]*) fail "$1.service: ExecStart=$line needs systemd's quoting or specifiers" ;; esac
  echo "$line"
}
server_line=$(exec_start seaprop-server)
worker_line=$(exec_start seaprop-worker)
# setpriv and the shell exec the program, so $! of `"${as_seaprop[@]}" ... &`
# is its pid (a shell function would put a subshell between).
as_seaprop=(setpriv --reuid=seaprop --regid=seaprop --init-groups -- /bin/sh -c 'cd / && exec "$@"' sh)
# The shipped configs serve and reach 127.0.0.1:50051.
if (exec 3<>/dev/tcp/127.0.0.1/50051) 2>/dev/null; then fail "127.0.0.1:50051 is already in use"; fi
# The user's token with the installed server program, as an admin makes one.
user_token=$("${as_seaprop[@]}" /usr/bin/seaprop-server --config /etc/seaprop/server.yaml \
               token create --role user --name package-test 2>>"$work/token.log")
# shellcheck disable=SC2086  # the unit's words, as systemd splits them
"${as_seaprop[@]}" $server_line >"$work/server.log" 2>&1 &
pids+=($!)
server_pid=$!
export SEAPROP_SERVER=127.0.0.1:50051 SEAPROP_TOKEN="$user_token"
for _ in $(seq 1 300); do
  if /usr/bin/seaprop case list >/dev/null 2>&1; then break; fi
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/server.log" >&2; fail "the server exited"; }
  sleep 0.1
done
/usr/bin/seaprop case list >/dev/null || fail "the server does not answer"
# shellcheck disable=SC2086
"${as_seaprop[@]}" $worker_line >"$work/worker.log" 2>&1 &
pids+=($!)
worker_pid=$!

# One case through the installed CLI: the installed example, its hull read
# from /usr/share/seaprop/data through the case's relative path.
case_file=/usr/share/seaprop/examples/dtc_waves_case3.yaml
/usr/bin/seaprop case create "$case_file" >/dev/null
run=$(/usr/bin/seaprop submit dtc-waves-case3 2>/dev/null)
timeout 300 /usr/bin/seaprop watch "$run" --plain >"$work/watch.log" 2>&1 ||
  { tail -n 20 "$work/watch.log" "$work/worker.log" >&2; fail "run $run did not succeed"; }
/usr/bin/seaprop show "$run" >"$work/show.txt"
head -n 1 "$work/show.txt" | grep -q SUCCEEDED || { cat "$work/show.txt" >&2; fail "run $run is not SUCCEEDED"; }
cat "$work/show.txt"

# SIGTERM, as systemctl stop sends it: both exit 0.
kill -TERM "$worker_pid"
wait "$worker_pid" || fail "the worker exited $? on SIGTERM"
kill -TERM "$server_pid"
wait "$server_pid" || fail "the server exited $? on SIGTERM"
pids=()

# remove keeps the data, the configs and the user; purge deletes them.
apt-get remove -y -qq seaprop >"$work/apt-remove.log" 2>&1 || { cat "$work/apt-remove.log" >&2; fail "apt-get remove"; }
[ ! -e /usr/bin/seaprop-server ] || fail "/usr/bin/seaprop-server is left after remove"
for path in /var/lib/seaprop/seaprop.db /etc/seaprop/server.yaml /etc/seaprop/worker.token; do
  [ -e "$path" ] || fail "$path is gone after remove (only purge deletes it)"
done
getent passwd seaprop >/dev/null || fail "the seaprop user is gone after remove"
apt-get purge -y -qq seaprop >"$work/apt-purge.log" 2>&1 || { cat "$work/apt-purge.log" >&2; fail "apt-get purge"; }
for path in /usr/bin/seaprop /etc/seaprop /var/lib/seaprop /var/lib/seaprop-worker /var/cache/seaprop-worker \
            /lib/systemd/system/seaprop-server.service /usr/share/seaprop; do
  [ ! -e "$path" ] || fail "$path is left after purge"
done
! getent passwd seaprop >/dev/null || fail "the seaprop user is left after purge"
[ -z "$(find /etc/systemd -name 'seaprop-*' 2>/dev/null)" ] || fail "unit links are left in /etc/systemd"
passed=1
echo "package-test: passed in ${SECONDS} s (run $run SUCCEEDED through the installed package; purged)"
