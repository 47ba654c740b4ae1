# The address the servers connect to: whichever dispatcher Job is running.
# Run one dispatcher at a time per farm.
apiVersion: v1
kind: Service
metadata:
  name: reyes-dispatch
  labels:
    app.kubernetes.io/name: netreyes
    app.kubernetes.io/component: dispatcher
spec:
  selector:
    app.kubernetes.io/name: netreyes
    app.kubernetes.io/component: dispatcher
  ports:
    - name: zmq
      port: 7700
      targetPort: zmq
      protocol: TCP
