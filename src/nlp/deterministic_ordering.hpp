#pragma once
// Makes MUMPS's SCOTCH ordering of the KKT matrix the same on every solve, so that the same
// problem gives the same solution bit for bit, run after run and solve after solve in one
// process (users diff solutions in regression tests).
//
// Two things made it differ (measured on the rajagopal18 preset: solutions 1e-13 apart, three
// runs, three results): SCOTCH 7 orders with worker threads whose results depend on scheduling,
// and its random generator carries on from one ordering to the next. So: SCOTCH_PTHREAD_NUMBER=1
// (read by SCOTCH from the environment; left alone if the user has set it) and the generator
// reset to its fixed seed before every solve. Cost: ~65 ms of the 0.6 s rajagopal80 study (one
// ordering thread instead of two).
#include <mutex>

namespace musco {

/// Call right before each Ipopt solve, from the thread that runs it (setenv is not thread-safe:
/// the first call sets the variable, before any worker thread reads the environment).
void makeOrderingDeterministic();

/// The generator is global: a reset while another thread's solve is ordering would change that
/// ordering. makeOrderingDeterministic() resets under this mutex; code that runs MUMPS analyses
/// from several threads at once (the Python bindings, python/src/mumps_serialization.cpp) holds
/// it around each analysis and resets the generator first, so every ordering starts from the
/// seed as in a lone solve.
std::mutex& orderingMutex();

}  // namespace musco
