# contimod's status, published on /contimo/status once a second (reliable, transient local, depth 1) by a
# daemon started with --ros2. One sample per daemon: several daemons are told apart by instance_id.
string instance_id
string version
float64 uptime_s
string[] robots
int32 workers
int32 queue_capacity
int32 queue_depth
int32 in_flight
uint64 received
OpCount[] counts
OpLatency[] latency
bool shutting_down
int32 clients
uint64 malformed
uint64 oversized
