# NATS with JetStream for clayd's replicated store (`clayd --store`): three
# nodes in one cluster, each with its own volume. clayd creates its stream
# and buckets with 3 replicas (CLAYD_STORE_REPLICAS=3), so every
# acknowledged operation is on a majority (2 of 3) of the nodes, and
# `sync_interval: always` makes each node fsync before it acknowledges.
# See deploy/README.md for what survives what.
#
# Both of NATS's hops are TLS: clients (clayd) must use TLS and log in as
# the user `clayd`, whose password is the Secret `clayd-nats` (key
# `password`, also mounted into clayd); routes between the nodes are mutual
# TLS, and a node accepts a route only from a certificate that names one of
# the route URLs below. Certificates: the Secret `nats-tls` (the nodes'
# certificate and key) and `clay-trust` (`ca.crt`, the CA they are checked
# against), made by hand (deploy/make-certs.sh) or by cert-manager
# (k8s/cert-manager.yaml); a sidecar reloads NATS when they change.
apiVersion: v1
kind: ConfigMap
metadata:
  name: nats-config
data:
  nats.conf: |
    server_name: $POD_NAME
    listen: 0.0.0.0:4222
    # Monitoring (the probes' /healthz) stays plain HTTP: it takes no
    # credentials and changes nothing; the NetworkPolicy below keeps it
    # in the cluster.
    http: 0.0.0.0:8222
    pid_file: /var/run/nats/nats.pid
    lame_duck_duration: 30s
    lame_duck_grace_period: 10s
    # Clients: TLS required (a plaintext CONNECT is refused), with the
    # nodes' certificate; clayd checks it against clay-trust's CA
    # (CLAYD_STORE_CA). To require client certificates too, add
    # `verify: true` here and give clayd --store-client-cert/-key.
    tls {
      cert_file: /etc/nats-tls/tls.crt
      key_file: /etc/nats-tls/tls.key
      ca_file: /etc/nats-tls/ca.crt
      timeout: 5
    }
    # Who may connect: clayd, with the password from the Secret (env, set
    # when the node starts: a new password needs a restart of the nodes).
    authorization {
      users: [
        { user: clayd, password: $NATS_CLAYD_PASSWORD }
      ]
    }
    jetstream {
      store_dir: /data/jetstream
      # fsync every write before acknowledging it (the default syncs every
      # two minutes, which a power loss on a majority could undo).
      sync_interval: always
      max_file_store: 10G
    }
    cluster {
      name: clay
      listen: 0.0.0.0:6222
      # Clients use the URLs they are given (CLAYD_STORE names all three
      # nodes by name), not the nodes' pod IPs, which the certificate does
      # not name.
      no_advertise: true
      # Routes: mutual TLS; the peer's certificate must name one of the
      # route URLs' hosts (the nats certificate's *.nats.… wildcard), so a
      # client certificate from the same CA (clayd's, Envoy's) cannot join.
      tls {
        cert_file: /etc/nats-tls/tls.crt
        key_file: /etc/nats-tls/tls.key
        ca_file: /etc/nats-tls/ca.crt
        verify: true
        verify_cert_and_check_known_urls: true
        timeout: 5
      }
      routes: [
        nats://nats-0.nats.default.svc.cluster.local:6222
        nats://nats-1.nats.default.svc.cluster.local:6222
        nats://nats-2.nats.default.svc.cluster.local:6222
      ]
      connect_retries: 120
    }
---
apiVersion: v1
kind: Service
metadata:
  name: nats
  labels: { app: nats }
spec:
  clusterIP: None
  publishNotReadyAddresses: true
  selector: { app: nats }
  ports:
    - { name: client, port: 4222, targetPort: client }
    - { name: cluster, port: 6222, targetPort: cluster }
    - { name: monitor, port: 8222, targetPort: monitor }
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: nats
  labels: { app: nats }
spec:
  serviceName: nats
  replicas: 3
  podManagementPolicy: Parallel
  selector:
    matchLabels: { app: nats }
  template:
    metadata:
      labels: { app: nats }
    spec:
      terminationGracePeriodSeconds: 60
      # The reloader signals nats-server (SIGHUP) through its pid file.
      shareProcessNamespace: true
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 1000
        fsGroup: 1000
      affinity:
        # One node of the cluster per machine: losing a machine loses one
        # copy, not a majority.
        podAntiAffinity:
          requiredDuringSchedulingIgnoredDuringExecution:
            - labelSelector:
                matchLabels: { app: nats }
              topologyKey: kubernetes.io/hostname
      containers:
        - name: nats
          image: nats:2.11-alpine
          args: ["--config", "/etc/nats/nats.conf"]
          env:
            - name: POD_NAME
              valueFrom: { fieldRef: { fieldPath: metadata.name } }
            - name: NATS_CLAYD_PASSWORD
              valueFrom: { secretKeyRef: { name: clayd-nats, key: password } }
          ports:
            - { name: client, containerPort: 4222 }
            - { name: cluster, containerPort: 6222 }
            - { name: monitor, containerPort: 8222 }
          resources:
            requests: { cpu: "1", memory: 1Gi }
            limits: { cpu: "2", memory: 2Gi }
          startupProbe:
            httpGet: { path: "/healthz?js-enabled-only=true", port: monitor }
            periodSeconds: 5
            failureThreshold: 60
          readinessProbe:
            httpGet: { path: "/healthz?js-server-only=true", port: monitor }
            periodSeconds: 10
          livenessProbe:
            httpGet: { path: "/healthz?js-enabled-only=true", port: monitor }
            periodSeconds: 30
          lifecycle:
            # Lame duck mode: clients move to the other nodes first.
            preStop:
              exec: { command: ["nats-server", "--signal", "ldm=/var/run/nats/nats.pid"] }
          volumeMounts:
            - { name: config, mountPath: /etc/nats }
            # A whole volume, never a subPath: the kubelet swaps a Secret's
            # files in place only in a full mount.
            - { name: tls, mountPath: /etc/nats-tls, readOnly: true }
            - { name: data, mountPath: /data }
            - { name: run, mountPath: /var/run/nats }
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
        # Reloads nats-server (SIGHUP) when its configuration or its
        # certificates change (cert-manager renews nats-tls; a replaced
        # Secret reaches the pod within the kubelet's sync period). NATS
        # reloads TLS without dropping connections.
        - name: reloader
          image: natsio/nats-server-config-reloader:0.23.0
          args:
            - -pid
            - /var/run/nats/nats.pid
            - -config
            - /etc/nats/nats.conf
            - -config
            - /etc/nats-tls/tls.crt
            - -config
            - /etc/nats-tls/tls.key
            - -config
            - /etc/nats-tls/ca.crt
          resources:
            requests: { cpu: 10m, memory: 16Mi }
            limits: { cpu: 100m, memory: 64Mi }
          volumeMounts:
            - { name: config, mountPath: /etc/nats }
            - { name: tls, mountPath: /etc/nats-tls, readOnly: true }
            - { name: run, mountPath: /var/run/nats }
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
      volumes:
        - name: config
          configMap: { name: nats-config }
        - name: tls
          projected:
            defaultMode: 0440
            sources:
              - secret:
                  name: nats-tls
                  items:
                    - { key: tls.crt, path: tls.crt }
                    - { key: tls.key, path: tls.key }
              - secret:
                  name: clay-trust
                  items:
                    - { key: ca.crt, path: ca.crt }
        - name: run
          emptyDir: {}
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests: { storage: 10Gi }
---
# At most one NATS node down at a time for voluntary disruptions (drains,
# upgrades): the stream keeps its majority.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: nats
spec:
  maxUnavailable: 1
  selector:
    matchLabels: { app: nats }
---
# Who reaches NATS (where the cluster's network plugin enforces
# NetworkPolicy): clients only from clayd's pods, routes only from the
# other nodes; monitoring (read-only, no credentials) from inside the
# cluster, for probes and scrapers. TLS and the password hold without it.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: nats
spec:
  podSelector:
    matchLabels: { app: nats }
  policyTypes: [Ingress]
  ingress:
    - from:
        - podSelector: { matchLabels: { app: clayd } }
      ports:
        - { port: client, protocol: TCP }
    - from:
        - podSelector: { matchLabels: { app: nats } }
      ports:
        - { port: cluster, protocol: TCP }
    - ports:
        - { port: monitor, protocol: TCP }
