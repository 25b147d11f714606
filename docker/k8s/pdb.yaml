# A node drain evicts at most one pod at a time, so the Service keeps answering.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: terrain-server
  labels:
    app.kubernetes.io/name: terrain-server
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: terrain-server
