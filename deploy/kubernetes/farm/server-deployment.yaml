# Render servers. They stay up between renders, reconnect when a dispatcher
# comes and goes, and may be scaled at any time:
#   kubectl scale deployment/reyes-server --replicas=16
apiVersion: apps/v1
kind: Deployment
metadata:
  name: reyes-server
  labels:
    app.kubernetes.io/name: netreyes
    app.kubernetes.io/component: server
spec:
  replicas: 4
  selector:
    matchLabels:
      app.kubernetes.io/name: netreyes
      app.kubernetes.io/component: server
  template:
    metadata:
      labels:
        app.kubernetes.io/name: netreyes
        app.kubernetes.io/component: server
    spec:
      # One server per node where possible: a server already uses all its CPUs.
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: netreyes
              app.kubernetes.io/component: server
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        # Makes the optional CURVE key Secret readable (mode 0440).
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: reyes-server
          image: netreyes:latest
          imagePullPolicy: IfNotPresent
          command: ["reyes-server"]
          # A container sees all the node's cores; render with the CPU limit.
          args: ["--connect", "tcp://reyes-dispatch:7700", "--threads", "$(REYES_THREADS)"]
          env:
            - name: REYES_THREADS
              valueFrom:
                resourceFieldRef:
                  containerName: reyes-server
                  resource: limits.cpu
                  divisor: "1"
          resources:
            requests:
              cpu: "4"
              memory: 4Gi
            limits:
              cpu: "4"
              memory: 8Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir: {}
