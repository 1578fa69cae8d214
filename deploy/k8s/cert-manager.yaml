# cert-manager (https://cert-manager.io) as the rotating alternative to
# making the TLS Secrets by hand (deploy/make-certs.sh): an internal CA and,
# issued by it, the Secrets that k8s/clayd.yaml and k8s/nats.yaml mount,
# renewed a month before they expire. clayd reloads its certificate when
# the kubelet swaps the new Secret in, NATS's reloader sidecar SIGHUPs
# NATS, and Envoy watches the files its SDS resources name
# (k8s/envoy-sds.yaml): no restarts (deploy/README.md, Rotating).
#
# The names and usages are make-certs.sh's. kubernetes-validate has no
# schema for cert-manager's resources, so deploy/check.py (run by .ci/run)
# checks this file's fields against cert-manager's v1 API and that its
# names agree with make-certs.sh's and with what the clients dial. Written
# for the `default` namespace, like the rest of deploy/k8s.
#
# Not made here: `clay-trust` (ca.crt only; the CA's own Secret, clay-ca,
# holds its private key and must not be mounted anywhere) — copy it once
# from clay-ca (deploy/README.md), or let trust-manager keep it; and
# Envoy's public certificate (`envoy-tls`), which comes from a public CA.

# The root: a self-signed CA whose key never leaves its Secret. Renewal
# keeps the key (rotationPolicy: Never), so certificates it signed before
# a renewal still verify against the renewed CA certificate.
apiVersion: cert-manager.io/v1
kind: Issuer
metadata:
  name: clay-selfsigned
spec:
  selfSigned: {}
---
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: clay-ca
spec:
  isCA: true
  commonName: clay internal CA
  subject:
    organizations: [clay]
  secretName: clay-ca
  duration: 87600h      # 10 years
  renewBefore: 720h
  privateKey:
    algorithm: ECDSA
    size: 256
    rotationPolicy: Never
  issuerRef: { name: clay-selfsigned, kind: Issuer, group: cert-manager.io }
---
apiVersion: cert-manager.io/v1
kind: Issuer
metadata:
  name: clay-ca
spec:
  ca:
    secretName: clay-ca
---
# clayd's serving certificate: the names clients (Envoy) use for the
# replicas' Service, and localhost for `kubectl port-forward`. Also a
# client certificate, for NATS if its `tls` block asks for one.
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: clayd-tls
spec:
  secretName: clayd-tls
  commonName: clayd
  subject:
    organizations: [clay]
  dnsNames:
    - clayd-replicas
    - clayd-replicas.default
    - clayd-replicas.default.svc
    - clayd-replicas.default.svc.cluster.local
    - localhost
  ipAddresses: ["127.0.0.1"]
  usages: [digital signature, server auth, client auth]
  duration: 2160h       # 90 days
  renewBefore: 720h
  privateKey: { algorithm: ECDSA, size: 256, encoding: PKCS8, rotationPolicy: Always }
  issuerRef: { name: clay-ca, kind: Issuer, group: cert-manager.io }
---
# The NATS nodes, for clients (the short names CLAYD_STORE uses; a wildcard
# needs two labels after it, so there is no `*.nats`) and for routes (the
# route URLs' FQDNs, which `verify_cert_and_check_known_urls` matches:
# clayd's certificate names none of them, so it cannot open a route).
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: nats-tls
spec:
  secretName: nats-tls
  commonName: nats
  subject:
    organizations: [clay]
  dnsNames:
    - nats-0.nats
    - nats-1.nats
    - nats-2.nats
    - "*.nats.default"
    - "*.nats.default.svc"
    - "*.nats.default.svc.cluster.local"
  usages: [digital signature, server auth, client auth]
  duration: 2160h
  renewBefore: 720h
  privateKey: { algorithm: ECDSA, size: 256, encoding: PKCS8, rotationPolicy: Always }
  issuerRef: { name: clay-ca, kind: Issuer, group: cert-manager.io }
---
# Envoy's client certificate towards clayd (clayd requires one:
# CLAYD_TLS_CLIENT_CA). Its subject is what clayd logs for the connection.
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: envoy-clayd-client
spec:
  secretName: envoy-clayd-client
  commonName: envoy
  subject:
    organizations: [clay]
  usages: [digital signature, client auth]
  duration: 2160h
  renewBefore: 720h
  privateKey: { algorithm: ECDSA, size: 256, encoding: PKCS8, rotationPolicy: Always }
  issuerRef: { name: clay-ca, kind: Issuer, group: cert-manager.io }
---
# Prometheus's client certificate for clayd's metrics (CLAYD_METRICS_TLS
# serves them with the same TLS, client CA included).
apiVersion: cert-manager.io/v1
kind: Certificate
metadata:
  name: prometheus-clayd-client
spec:
  secretName: prometheus-clayd-client
  commonName: prometheus
  subject:
    organizations: [clay]
  usages: [digital signature, client auth]
  duration: 2160h
  renewBefore: 720h
  privateKey: { algorithm: ECDSA, size: 256, encoding: PKCS8, rotationPolicy: Always }
  issuerRef: { name: clay-ca, kind: Issuer, group: cert-manager.io }
