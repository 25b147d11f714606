# terrain-server replicas: stateless, every pod serves the same read-only tiles.
# The image (docker/Dockerfile) carries the sample terrain in /data. For real tiles, mount them
# read-only over /data: the commented volume below (a ReadOnlyMany claim, filled once), or bake
# them into an image of your own FROM terrain-server.
# Resources: measured on the project's 2-core machine (docker/README.md, docs/scaling.md).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: terrain-server
  labels:
    app.kubernetes.io/name: terrain-server
spec:
  # No `replicas`: the HPA (hpa.yaml, 2-10) owns the count; a value here would be reset by
  # every `kubectl apply`.
  revisionHistoryLimit: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: terrain-server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: terrain-server
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      # SIGTERM: the server closes its listening socket and finishes the requests in flight.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: terrain-server
          image: terrain-server:local        # push docker/Dockerfile's image and name it here
          imagePullPolicy: IfNotPresent
          # The image's ENTRYPOINT is terrain-server --host 0.0.0.0 --port 8080.
          args: ["--no-access-log", "/data"]
          ports:
            - name: http
              containerPort: 8080
          lifecycle:
            # Let the Service's endpoints drop the pod before the server stops accepting.
            preStop:
              exec:
                command: ["sleep", "5"]
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            # Lenient: a probe waits for a free worker like any request, so a pod whose 64
            # workers are all busy (or held by 64 keep-alive clients) answers late. Readiness
            # takes it out of the Service meanwhile; liveness restarts it only after a minute.
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 6
          startupProbe:
            # Every tile is loaded before the server listens: allow big terrains 5 minutes.
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 5
            failureThreshold: 60
          resources:
            requests:
              # 21 us of CPU per single-point GET measured (server side, user + system), so
              # 500m is ~24k GET/s at full use; the HPA scales out at 70 % of it.
              cpu: 500m
              # RSS 130 MB idle and under GET load (the shared libraries of OpenImageIO are
              # most of it); 270 MB with two 1M-point JSON batches in flight.
              memory: 320Mi
            limits:
              # 565 MB peak measured with four 1M-point JSON batches in flight (~110 MB each
              # above idle). Heavier batch concurrency needs a higher limit or lower
              # --max-points / --max-body-mb.
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
      #     volumeMounts:
      #       - name: tiles
      #         mountPath: /data
      #         readOnly: true
      # volumes:
      #   - name: tiles
      #     persistentVolumeClaim:
      #       claimName: terrain-tiles     # ReadOnlyMany, holding terrain.json + tiles/
      #       readOnly: true
