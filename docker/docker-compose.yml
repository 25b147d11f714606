# N terrain-server replicas behind nginx, the tiles mounted read-only.
#
#   docker compose -f docker/docker-compose.yml up --build -d     # http://127.0.0.1:8080
#   docker compose -f docker/docker-compose.yml up -d --scale terrain=5 \
#     && docker compose -f docker/docker-compose.yml exec nginx \
#          nginx -p /var/cache/nginx/ -c /etc/nginx/terrain/nginx.conf -g 'pid /tmp/nginx.pid;' -s reload
#
# nginx resolves the service name `terrain` to every replica's address when it starts (and on
# reload; also reload after a rebuild or a replica's restart): see nginx/upstream.conf. No Docker engine runs on the project's machines, so this file
# has not been run there; docker/README.md says what was checked instead.
services:
  terrain:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: terrain-server:local
    # Flags go after the image's ENTRYPOINT (terrain-server --host 0.0.0.0 --port 8080).
    # --threads 128: nginx keeps up to worker_processes x 32 keep-alive connections to the
    # group, each holding one server worker (nginx/upstream.conf).
    command: ["--threads", "128", "--no-access-log", "/data"]
    volumes:
      - type: bind
        source: ../data          # where the tiles live: a host folder (or a volume), read-only
        target: /data
        read_only: true
    read_only: true              # the server writes nothing
    expose:
      - "8080"
    deploy:
      replicas: 3
      resources:
        limits:
          cpus: "1.0"
          memory: 1g             # sized in docs/scaling.md (idle 130 MB, +~110 MB per 1M-point batch)
    stop_signal: SIGTERM         # graceful: requests in flight finish
    stop_grace_period: 15s
    restart: unless-stopped
    # healthcheck: the image's HEALTHCHECK (curl /healthz every 10 s)

  nginx:
    image: nginx:1.26-bookworm
    # The ONE config, docker/nginx/nginx.conf, with its two includes beside it (upstream.conf:
    # the `terrain` service; listen.conf: port 80). Temp files under the prefix /var/cache/nginx.
    command: ["nginx", "-p", "/var/cache/nginx/", "-c", "/etc/nginx/terrain/nginx.conf", "-e", "stderr",
              "-g", "daemon off; pid /tmp/nginx.pid;"]
    volumes:
      - type: bind
        source: ./nginx
        target: /etc/nginx/terrain
        read_only: true
    ports:
      - "8080:80"
    depends_on:
      terrain:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "--max-time", "2", "-o", "/dev/null", "http://127.0.0.1/nginx-healthz"]
      interval: 10s
      timeout: 3s
      retries: 3
    stop_signal: SIGQUIT         # nginx's graceful stop
    stop_grace_period: 20s
    restart: unless-stopped
