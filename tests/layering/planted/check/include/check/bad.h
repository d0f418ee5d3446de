#include <fileio/output_file.h>
