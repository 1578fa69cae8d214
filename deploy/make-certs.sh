#!/usr/bin/env bash
# Certificates for deploy/k8s made with openssl, for a first deployment, a
# cluster without cert-manager, or a throwaway check (.ci/run's deploy
# section uses it): a CA, and signed by it the same certificates, with the
# same names, as k8s/cert-manager.yaml's Certificates.
#
#   bash deploy/make-certs.sh OUT_DIR [NAMESPACE]     (NAMESPACE: default)
#
# Writes OUT_DIR/ca.{crt,key} and OUT_DIR/NAME.{crt,key} for
#   clayd            clayd's serving certificate (the Service's names,
#                    localhost for `kubectl port-forward`); also a client
#                    certificate, for NATS if its `tls` asks for one
#   nats             the NATS nodes, for clients and for their routes: the
#                    pods' short names (nats-0.nats …, as CLAYD_STORE names
#                    them; a wildcard needs two labels after it, so
#                    `*.nats` would not do) and wildcards for the longer ones
#   envoy-client     Envoy's client certificate towards clayd (mTLS)
#   prometheus-client  the scraper's client certificate for clayd's metrics
#   envoy            Envoy's public listener, for PUBLIC_NAME (default
#                    clay.example.com) — in production use a public CA
# deploy/README.md turns them into the Secrets the manifests mount.
# Keys are ECDSA P-256 in PKCS#8; leaves last CLAY_CERT_DAYS (default 90)
# days, the CA CLAY_CA_DAYS (default 3650). ca.key signs everything: keep
# it offline, never in the cluster.
set -euo pipefail

out=${1:?usage: make-certs.sh OUT_DIR [NAMESPACE]}
ns=${2:-default}
public=${PUBLIC_NAME:-clay.example.com}
days=${CLAY_CERT_DAYS:-90}
ca_days=${CLAY_CA_DAYS:-3650}
command -v openssl >/dev/null || { echo "make-certs.sh: needs openssl" >&2; exit 1; }

mkdir -p "$out"
cd "$out"
umask 077
key_args=(-newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes)

if [[ ! -s ca.key ]]; then
  openssl req -x509 "${key_args[@]}" -keyout ca.key -out ca.crt -days "$ca_days" \
    -subj "/O=clay/CN=clay internal CA" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign" 2>/dev/null
fi

# leaf NAME SUBJECT EXTENDED_KEY_USAGE [SUBJECT_ALT_NAMES]
leaf() {
  local name=$1 subject=$2 eku=$3 san=${4:-}
  openssl req -new "${key_args[@]}" -keyout "$name.key" -out "$name.csr" -subj "$subject" 2>/dev/null
  {
    echo "basicConstraints=critical,CA:FALSE"
    echo "keyUsage=critical,digitalSignature"
    echo "extendedKeyUsage=$eku"
    if [[ -n $san ]]; then echo "subjectAltName=$san"; fi
  } >"$name.ext"
  openssl x509 -req -in "$name.csr" -CA ca.crt -CAkey ca.key -set_serial "0x$(openssl rand -hex 16)" \
    -days "$days" -sha256 -extfile "$name.ext" -out "$name.crt" 2>/dev/null
  rm -f "$name.csr" "$name.ext"
  openssl verify -CAfile ca.crt "$name.crt" >/dev/null
}

svc=clayd-replicas
leaf clayd "/O=clay/CN=clayd" serverAuth,clientAuth \
  "DNS:$svc,DNS:$svc.$ns,DNS:$svc.$ns.svc,DNS:$svc.$ns.svc.cluster.local,DNS:localhost,IP:127.0.0.1"
leaf nats "/O=clay/CN=nats" serverAuth,clientAuth \
  "DNS:nats-0.nats,DNS:nats-1.nats,DNS:nats-2.nats,DNS:*.nats.$ns,DNS:*.nats.$ns.svc,DNS:*.nats.$ns.svc.cluster.local"
leaf envoy-client "/O=clay/CN=envoy" clientAuth
leaf prometheus-client "/O=clay/CN=prometheus" clientAuth
leaf envoy "/O=clay/CN=$public" serverAuth "DNS:$public"
chmod 644 ./*.crt
echo "make-certs.sh: wrote $(ls ./*.crt ./*.key | tr '\n' ' ')in $PWD"
