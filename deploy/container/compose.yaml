# contimo on one host: the daemon, a status watcher, the HTTP gateway and the pick-and-place scheduler example.
#   docker compose -f deploy/container/compose.yaml up -d        (or podman-compose)
# Several daemons as one service (README.md, "Several daemons as one service"): each replica reads requests in
# its own partition (a random instance id per container) and clients spread over them:
#   CONTIMO_UNADDRESSED=no docker compose -f deploy/container/compose.yaml up -d --scale contimod=3
# Networking: every service uses the host network (DDS discovery is UDP and the default profile is
# loopback-only) and the host IPC namespace (Fast DDS shared memory between containers lives in /dev/shm;
# without `ipc: host` same-host traffic falls back to loopback UDP only if the profile allows it).
# Across hosts: mount a profile whose UDPv4 transport allows the cell's interface and lists the other hosts
# as initial peers (CONTIMO_PROFILE), and open the DDS ports (UDP 7400 + 250 x domain and up).
x-contimo: &contimo
  image: localhost/contimo:latest
  network_mode: host
  ipc: host
  environment: &env
    CONTIMO_DOMAIN: "7"
    CONTIMO_LOG_FORMAT: json
    # CONTIMO_PROFILE: /etc/contimo/profile.xml       # with the volume below
    # CONTIMO_ROBOT_DIR: /etc/contimo/robots
  # volumes:
  #   - ./my-profile.xml:/etc/contimo/profile.xml:ro
  #   - ./my-robots:/etc/contimo/robots:ro

services:
  contimod:
    <<: *contimo
    build:
      context: ../..
      dockerfile: deploy/container/Containerfile
      # args: { BASE: localhost/debian:bookworm }      # without a registry (see deploy/README.md)
    command: ["contimod"]
    environment:
      <<: *env
      # yes: also answer clients that name no instance. With --scale contimod=N>1 set it to no (at most one
      # daemon may say yes, and a scaled service cannot tell its replicas apart).
      CONTIMO_UNADDRESSED: "${CONTIMO_UNADDRESSED:-yes}"
    stop_signal: SIGTERM
    stop_grace_period: 5s
    restart: unless-stopped
    # The image's HEALTHCHECK (a DDS ping within 1 s) applies; depends_on below waits for it.

  status-watcher:
    <<: *contimo
    command: ["watch"]
    environment:
      <<: *env
      CONTIMO_WATCH_S: "5"
    depends_on:
      contimod: { condition: service_healthy }

  # contimo-gateway (clients/gateway/): the HTTP API, Prometheus /metrics and the live page on the host's
  # 127.0.0.1:8080 (host network). Set CONTIMO_GATEWAY_TOKEN to require a bearer token; to serve other hosts,
  # listen on their interface and put TLS in front.
  gateway:
    <<: *contimo
    command: ["contimo-gateway", "--listen", "127.0.0.1:8080"]  # reads CONTIMO_DOMAIN itself
    stop_signal: SIGTERM
    stop_grace_period: 5s
    restart: unless-stopped
    depends_on:
      contimod: { condition: service_healthy }

  # contimo-pick-and-place (clients/pick_and_place/) asks contimod to plan every job (several in flight) and
  # prints the schedule once, then exits: a one-shot example behind the compose profile `examples`
  # (`docker compose --profile examples up`). The entrypoint adds --domain only for contimod, hence the shell
  # ($$ is compose's escape: the container's own CONTIMO_DOMAIN is meant).
  pick-and-place:
    <<: *contimo
    profiles: ["examples"]
    command: ["bash", "-c", "exec contimo-pick-and-place --domain \"$${CONTIMO_DOMAIN}\" --timeout 10 --jobs /etc/contimo/jobs.json"]
    volumes:
      - ../../clients/pick_and_place/jobs.example.json:/etc/contimo/jobs.json:ro
    restart: "no"
    depends_on:
      contimod: { condition: service_healthy }
