#!/usr/bin/env bash
# deploy/'s checks, offline (.ci/run runs this; needs python3 with PyYAML,
# kubernetes-validate, nats-server and openssl on PATH):
#   1. the Kubernetes manifests against the API schemas (kubernetes-validate
#      --strict); cert-manager.yaml is not among them: kubernetes-validate
#      has no schema for cert-manager's resources and would pass them with a
#      warning, so check.py checks them structurally instead;
#   2. check.py: cert-manager.yaml's fields, the names that must agree
#      across the files, and throwaway certificates from make-certs.sh
#      against cert-manager.yaml's;
#   3. NATS's configuration by `nats-server -t` (which opens the certificate
#      files and needs the password's variable set);
#   4. one NATS node started from that configuration on loopback: clayd's
#      user gets in over TLS, a wrong password and plaintext do not.
set -euo pipefail
cd "$(dirname "$0")/.."

tmp=$(mktemp -d)
nats_pid=
cleanup() {
  if [[ -n $nats_pid ]]; then kill "$nats_pid" 2>/dev/null || true; wait "$nats_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

echo "-- kubernetes-validate"
kubernetes-validate --strict deploy/k8s/clayd.yaml deploy/k8s/nats.yaml deploy/k8s/envoy-sds.yaml

echo "-- throwaway certificates (make-certs.sh), cert-manager.yaml and the names across files (check.py)"
bash deploy/make-certs.sh "$tmp/certs" >/dev/null
host=$(python3 deploy/check.py manifests "$tmp/certs" "$tmp")

echo "-- nats-server -t"
password=$(openssl rand -hex 32)
POD_NAME=nats-0 NATS_CLAYD_PASSWORD=$password nats-server -t -c "$tmp/nats.conf"

echo "-- one NATS node from that configuration: TLS and the clayd user"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
POD_NAME=nats-0 NATS_CLAYD_PASSWORD=$password nats-server -c "$tmp/nats-live.conf" \
  -a 127.0.0.1 -p "$port" -m 0 --cluster_listen nats://127.0.0.1:-1 >"$tmp/nats.log" 2>&1 &
nats_pid=$!
for _ in $(seq 50); do
  if python3 -c "import socket,sys; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null; then break; fi
  sleep 0.1
done
if ! python3 deploy/check.py nats-client "$port" "$tmp/certs/ca.crt" "$password" "$host"; then
  tail -20 "$tmp/nats.log" >&2
  exit 1
fi
echo "deploy: ok"
