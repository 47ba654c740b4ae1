# Scenes in /data/scenes, images and statistics in /data/out; the dispatcher
# mounts it (only the dispatcher reads scenes: it ships them to the servers).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: netreyes-data
  labels:
    app.kubernetes.io/name: netreyes
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 20Gi
