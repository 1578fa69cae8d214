# clayd on Kubernetes: a Deployment with gRPC health probes, a headless
# Service for the replicas, and an Envoy front that keeps each session on one
# replica (see deploy/README.md).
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
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      terminationGracePeriodSeconds: 30
      containers:
        - name: clayd
          image: clayd:latest
          ports:
            - { name: grpc, containerPort: 50051 }
            - { name: metrics, containerPort: 9090 }
          env:
            - { name: CLAYD_MAX_SESSIONS, value: "64" }
            - { name: CLAYD_MAX_THREADS_PER_SESSION, value: "4" }
            - { name: CLAYD_DRAIN_SECONDS, value: "20" }
            # Sessions are stored here (operation log, snapshots) and come
            # back when the container restarts. An emptyDir outlives a
            # crash of the container, not the pod: surviving the loss of a
            # pod needs the replicated log (issue 11) or a PersistentVolume.
            - { name: CLAYD_DATA_DIR, value: /var/lib/clayd }
          resources:
            requests: { cpu: "2", memory: 2Gi }
            limits: { cpu: "4", memory: 8Gi }
          # Native gRPC probes against grpc.health.v1.Health.
          readinessProbe:
            grpc: { port: 50051, service: clay.v1.Clay }
            periodSeconds: 5
          livenessProbe:
            grpc: { port: 50051 }
            periodSeconds: 10
            failureThreshold: 3
          volumeMounts:
            - { name: sessions, mountPath: /var/lib/clayd }
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
      volumes:
        - name: sessions
          emptyDir: {}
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
