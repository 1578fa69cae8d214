#!/usr/bin/env bash
# Issue 21's goals, measured in one sitting from built binaries:
#  1. TLS's cost on ack latency: `clay load` against a plaintext clayd and
#     a TLS clayd on loopback, for 1 session and for 32 sessions × 4 viewers;
#  2. a create flood from one key (10 000 attempts a second) against
#     another key's ack latency, quiet vs flooded, under create quotas.
# Usage: bench/tls/run.sh [REPEATS]   (CLAYD, CLAY: the binaries; default target/release)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
CLAYD=${CLAYD:-$root/target/release/clayd}
CLAY=${CLAY:-$root/target/release/clay}
repeats=${1:-3}
dir=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$dir"' EXIT

# A CA and a certificate for 127.0.0.1.
openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 \
  -subj /CN=bench-ca -keyout "$dir/ca.key" -out "$dir/ca.pem" 2>/dev/null
openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -subj /CN=clayd \
  -keyout "$dir/key.pem" -out "$dir/req.csr" 2>/dev/null
printf 'subjectAltName=IP:127.0.0.1\n' > "$dir/ext"
openssl x509 -req -in "$dir/req.csr" -CA "$dir/ca.pem" -CAkey "$dir/ca.key" -CAcreateserial \
  -days 2 -extfile "$dir/ext" -out "$dir/cert.pem" 2>/dev/null

port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
start() { # start NAME ARGS...: clayd in the background, waits for its port
  local name=$1; shift
  local p; p=$(port)
  "$CLAYD" --addr "127.0.0.1:$p" --ephemeral --max-sessions 512 "$@" >"$dir/$name.log" 2>&1 &
  echo $! >"$dir/$name.pid"
  for _ in $(seq 100); do
    grep -q 'clayd serving' "$dir/$name.log" && { echo "$p"; return; }
    sleep 0.1
  done
  cat "$dir/$name.log" >&2; exit 1
}
stop() { kill "$(cat "$dir/$1.pid")"; wait "$(cat "$dir/$1.pid")" 2>/dev/null || true; }
load() { "$CLAY" load --duration 6 --size 64 "$@" | grep -o 'ack p50=[0-9]*µs p99=[0-9]*µs\|flood:.*'; }

echo "== 1. TLS vs plaintext (ack latency, ApplyStrokes closed loop), $repeats runs each, alternating"
plain=$(start plain)
tls=$(start tls --tls-cert "$dir/cert.pem" --tls-key "$dir/key.pem")
for shape in "--sessions 1 --viewers 0" "--sessions 32 --viewers 4"; do
  for r in $(seq "$repeats"); do
    echo "plain $shape: $(load --addr "http://127.0.0.1:$plain" $shape)"
    echo "tls   $shape: $(load --addr "https://127.0.0.1:$tls" --ca-cert "$dir/ca.pem" $shape)"
  done
done
stop plain; stop tls

echo "== 2. a create flood from one key vs another key's acks (quota: 60 creates a minute, 8 sessions a key)"
printf %s flood-key | "$CLAYD" hash-token flood >"$dir/keys"
printf %s quiet-key | "$CLAYD" hash-token quiet >>"$dir/keys"
q=$(start quota --create-tokens "$dir/keys" --quota-creates-per-minute 60 --quota-sessions 8)
for r in $(seq "$repeats"); do
  echo "quiet:   $(load --addr "http://127.0.0.1:$q" --sessions 4 --viewers 0 --create-key quiet-key)"
  echo "flooded: $(load --addr "http://127.0.0.1:$q" --sessions 4 --viewers 0 --create-key quiet-key --flood-creates 10000 --flood-key flood-key | tr '\n' ' ')"
done
stop quota
