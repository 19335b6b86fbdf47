# contimod's time from receipt to reply for one operation, over the recent window [microseconds].
string op
uint64 samples
float64 p50_us
float64 p90_us
float64 p99_us
float64 max_us
