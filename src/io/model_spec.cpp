#include "io/model_spec.hpp"
