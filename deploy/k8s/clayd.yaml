# clayd on Kubernetes: a Deployment with gRPC health probes, a headless
# Service for the replicas, sessions kept in NATS JetStream (k8s/nats.yaml)
# so that any replica can take a session over, and an Envoy front that
# hashes on the session id (see deploy/README.md).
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
            # Sessions live in JetStream (k8s/nats.yaml), replicated 3 ways:
            # when a replica dies or drains, the next call for one of its
            # sessions takes it over on another replica.
            - name: CLAYD_STORE
              value: nats://nats-0.nats:4222,nats://nats-1.nats:4222,nats://nats-2.nats:4222
            - { name: CLAYD_STORE_REPLICAS, value: "3" }
            # A dead replica's sessions move after this long.
            - { name: CLAYD_LEASE_MS, value: "3000" }
            # What other replicas tell clients (`x-clay-holder`) while this
            # pod holds a session.
            - name: POD_IP
              valueFrom: { fieldRef: { fieldPath: status.podIP } }
            - { name: CLAYD_ADVERTISE_ADDR, value: "$(POD_IP):50051" }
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
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: { drop: [ALL] }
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
