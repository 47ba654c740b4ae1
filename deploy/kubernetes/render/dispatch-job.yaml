# The dispatcher for one scene: listens on 7700 (Service reyes-dispatch), hands
# buckets to the servers, writes the image to the data volume and exits.
apiVersion: batch/v1
kind: Job
metadata:
  name: reyes-dispatch
  labels:
    app.kubernetes.io/name: netreyes
    app.kubernetes.io/component: dispatcher
spec:
  # A failed render stays failed; rerun it (with --resume to keep finished work).
  backoffLimit: 0
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: netreyes
        app.kubernetes.io/component: dispatcher
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        - name: make-output-dir
          image: netreyes:latest
          imagePullPolicy: IfNotPresent
          command: ["mkdir", "-p", "/data/scenes", "/data/out"]
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: data
              mountPath: /data
      containers:
        - name: reyes-dispatch
          image: netreyes:latest
          imagePullPolicy: IfNotPresent
          command: ["reyes-dispatch"]
          args: ["$(REYES_SCENE)", "-o", "$(REYES_OUTPUT)", "--listen", "tcp://*:7700",
                 "--min-servers", "$(REYES_MIN_SERVERS)", "--stats", "$(REYES_STATS)"]
          env:
            # The demo scene ships in the image; put your own in /data/scenes.
            - name: REYES_SCENE
              value: /usr/local/share/netreyes/scenes/demo.rib
            - name: REYES_OUTPUT
              value: /data/out/demo.exr
            - name: REYES_STATS
              value: /data/out/demo.stats.json
            - name: REYES_MIN_SERVERS
              value: "1"
          # Scenes find their textures and archives relative to this.
          workingDir: /data/scenes
          ports:
            - name: zmq
              containerPort: 7700
              protocol: TCP
          resources:
            requests:
              cpu: "1"
              memory: 2Gi
            limits:
              memory: 8Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: data
              mountPath: /data
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: netreyes-data
        - name: tmp
          emptyDir: {}
