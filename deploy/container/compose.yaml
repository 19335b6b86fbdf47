# contimo on one host: the daemon, a status watcher and (pending) the pick-and-place scheduler example.
#   docker compose -f deploy/container/compose.yaml up -d        (or podman-compose)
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

  # PENDING: contimo-pick-and-place (clients/pick_and_place/) is in the image since it was committed, but it
  # plans in-process only (--local): the daemon's `plan` operation is not wired yet, so it does not talk to
  # contimod. It runs once over the mounted job list and exits. It sits behind the compose profile `examples`
  # (`docker compose --profile examples up`); drop --local when it asks the daemon.
  pick-and-place:
    <<: *contimo
    profiles: ["examples"]
    command: ["contimo-pick-and-place", "--local", "--jobs", "/etc/contimo/jobs.json"]
    volumes:
      - ../../clients/pick_and_place/jobs.example.json:/etc/contimo/jobs.json:ro
    restart: "no"
    depends_on:
      contimod: { condition: service_healthy }
