# clayd on Kubernetes: a Deployment with gRPC health probes, a headless
# Service for the replicas, sessions kept in NATS JetStream (k8s/nats.yaml)
# so that any replica can take a session over, and an Envoy front that
# hashes on the session id (see deploy/README.md).
#
# Both hops are TLS. Clients (Envoy, Prometheus) reach clayd over TLS with
# a client certificate from the cluster's CA (mTLS); clayd reaches NATS over
# TLS as the NATS user `clayd`. Creating a session needs a create key
# (`--create-tokens`). What clayd mounts — Secrets, made by hand or by
# cert-manager (k8s/cert-manager.yaml), see deploy/README.md:
#   clayd-tls            kubernetes.io/tls: clayd's certificate and key
#   clay-trust           ca.crt: the CA that clients' and NATS's
#                        certificates are checked against
#   clayd-create-tokens  create-tokens: `NAME sha256:HEX` lines (hashes only)
#   clayd-nats           password: clayd's NATS password
#   clayd-admin          token: the admin token (optional)
# clayd re-reads the certificate, key, CA and create keys when the kubelet
# swaps the files in (no restart; existing streams go on).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: clayd
  labels: { app: clayd }
spec:
  replicas: 3
  selector:
    matchLabels: { app: clayd }
  template:
    metadata:
      labels: { app: clayd }
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        # Over TLS, with a client certificate (deploy/README.md, metrics).
        prometheus.io/scheme: "https"
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        # The mounted secrets are readable by this group only.
        fsGroup: 10001
      terminationGracePeriodSeconds: 30
      containers:
        - name: clayd
          image: clayd:latest
          ports:
            - { name: grpc, containerPort: 50051 }
            - { name: metrics, containerPort: 9090 }
            - { name: health, containerPort: 8081 }
          env:
            - { name: CLAYD_MAX_SESSIONS, value: "64" }
            - { name: CLAYD_MAX_THREADS_PER_SESSION, value: "4" }
            - { name: CLAYD_DRAIN_SECONDS, value: "20" }
            # TLS on the gRPC / gRPC-web / viewer port (plaintext is
            # refused), and on the metrics port.
            - { name: CLAYD_TLS_CERT, value: /etc/clayd/tls/tls.crt }
            - { name: CLAYD_TLS_KEY, value: /etc/clayd/tls/tls.key }
            # mTLS: only holders of a certificate from this CA (Envoy,
            # Prometheus) may connect. Remove it to let clients in with
            # server-side TLS only.
            - { name: CLAYD_TLS_CLIENT_CA, value: /etc/clayd/tls/ca.crt }
            - { name: CLAYD_METRICS_TLS, value: "true" }
            # Plaintext, grpc.health.v1.Health only: for the kubelet's
            # probes, which cannot speak TLS.
            - { name: CLAYD_HEALTH_ADDR, value: "0.0.0.0:8081" }
            # Creating and forking need `authorization: Bearer <key>` for a
            # key this file names; each key has the quotas below (held by
            # each replica: a key may reach them on every replica).
            - { name: CLAYD_CREATE_TOKENS, value: /etc/clayd/create-tokens/create-tokens }
            - { name: CLAYD_QUOTA_SESSIONS, value: "16" }
            - { name: CLAYD_QUOTA_CELLS, value: "67108864" }   # 2^26: two sessions of the largest size
            - { name: CLAYD_QUOTA_CREATES_PER_MINUTE, value: "60" }
            # Also the burst: an ApplyStrokes batch larger than this is
            # refused outright, so keep it at least the largest batch
            # clients send (--max-commands-per-batch, 4096).
            - { name: CLAYD_QUOTA_COMMANDS_PER_SECOND, value: "4096" }
            - name: CLAYD_ADMIN_TOKEN
              valueFrom: { secretKeyRef: { name: clayd-admin, key: token, optional: true } }
            # Sessions live in JetStream (k8s/nats.yaml), replicated 3 ways:
            # when a replica dies or drains, the next call for one of its
            # sessions takes it over on another replica. tls:// refuses a
            # NATS that does not speak TLS; its certificate is checked
            # against clay-trust's CA.
            - name: CLAYD_STORE
              value: tls://nats-0.nats:4222,tls://nats-1.nats:4222,tls://nats-2.nats:4222
            - { name: CLAYD_STORE_CA, value: /etc/clayd/tls/ca.crt }
            - { name: CLAYD_STORE_USER, value: clayd }
            - { name: CLAYD_STORE_PASSWORD_FILE, value: /etc/clayd/nats/password }
            - { name: CLAYD_STORE_REPLICAS, value: "3" }
            # A dead replica's sessions move after this long.
            - { name: CLAYD_LEASE_MS, value: "3000" }
            # What other replicas tell clients (`x-clay-holder`) while this
            # pod holds a session. clayd's certificate does not name pod
            # IPs: clients go through Envoy, which retries such a refusal
            # on another replica by itself.
            - name: POD_IP
              valueFrom: { fieldRef: { fieldPath: status.podIP } }
            - { name: CLAYD_ADVERTISE_ADDR, value: "$(POD_IP):50051" }
          volumeMounts:
            # Whole volumes, never subPath: the kubelet swaps a Secret's
            # files in place (a symlink flip) only in a full mount, and
            # clayd follows the symlinks when it polls them.
            - { name: tls, mountPath: /etc/clayd/tls, readOnly: true }
            - { name: create-tokens, mountPath: /etc/clayd/create-tokens, readOnly: true }
            - { name: nats, mountPath: /etc/clayd/nats, readOnly: true }
          resources:
            requests: { cpu: "2", memory: 2Gi }
            limits: { cpu: "4", memory: 8Gi }
          # Native gRPC probes against grpc.health.v1.Health, on the
          # plaintext health port.
          readinessProbe:
            grpc: { port: 8081, service: clay.v1.Clay }
            periodSeconds: 5
          livenessProbe:
            grpc: { port: 8081 }
            periodSeconds: 10
            failureThreshold: 3
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
      volumes:
        - name: tls
          projected:
            defaultMode: 0440
            sources:
              - secret:
                  name: clayd-tls
                  items:
                    - { key: tls.crt, path: tls.crt }
                    - { key: tls.key, path: tls.key }
              - secret:
                  name: clay-trust
                  items:
                    - { key: ca.crt, path: ca.crt }
        - name: create-tokens
          secret:
            secretName: clayd-create-tokens
            defaultMode: 0440
            items:
              - { key: create-tokens, path: create-tokens }
        - name: nats
          secret:
            secretName: clayd-nats
            defaultMode: 0440
            items:
              - { key: password, path: password }
---
apiVersion: v1
kind: Service
metadata:
  name: clayd-replicas
spec:
  clusterIP: None
  selector: { app: clayd }
  ports:
    - { name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc }
