# Replies contimod sent for one operation with one status, since it started.
string op
int32 status
uint64 count
