#pragma once
// O(N^2) references for the contact search: every (slave, face) pair, checked directly.
#include <utility>
#include <vector>

#include "contact_engine.hpp"

namespace contact_test {

using PairList = std::vector<std::pair<crackle::Index, crackle::Index>>;  // (slave, face), sorted

// Pairs within buffer + depth + end ramp of each other, the slave not on the face's triangle.
PairList bruteCandidates(const crackle::Model& m, const crackle::contact::Engine& e);
// Pairs in contact now: the slave behind the face, less deep than its depth, along the face
// or within the end ramps beyond its ends.
PairList bruteContacts(const crackle::Model& m, const crackle::contact::Engine& e);
PairList engineCandidates(const crackle::contact::Engine& e);
PairList engineContacts(const crackle::contact::Engine& e);

}  // namespace contact_test
