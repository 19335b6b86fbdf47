// Preprocessed by check_client_header.cmake: what a user of client.hpp alone sees.
#include "contimo_client/client.hpp"
