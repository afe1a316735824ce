// A runtime file that includes a trainer: the include check must refuse it.
#include "training/train_model.h"
