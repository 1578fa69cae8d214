# NATS with JetStream for clayd's replicated store (`clayd --store`): three
# nodes in one cluster, each with its own volume. clayd creates its stream
# and buckets with 3 replicas (CLAYD_STORE_REPLICAS=3), so every
# acknowledged operation is on a majority (2 of 3) of the nodes, and
# `sync_interval: always` makes each node fsync before it acknowledges.
# See deploy/README.md for what survives what.
apiVersion: v1
kind: ConfigMap
metadata:
  name: nats-config
data:
  nats.conf: |
    server_name: $POD_NAME
    listen: 0.0.0.0:4222
    http: 0.0.0.0:8222
    pid_file: /var/run/nats/nats.pid
    lame_duck_duration: 30s
    lame_duck_grace_period: 10s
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
            - { name: data, mountPath: /data }
            - { name: run, mountPath: /var/run/nats }
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
      volumes:
        - name: config
          configMap: { name: nats-config }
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
