#pragma once
// The entries of the table of card fields (fields_table.cpp), made once for card_specs().

#include <vector>

#include "hsri3d/deck/fields.h"

namespace hsri3d::deck_detail {

std::vector<CardSpec> make_card_specs();

}  // namespace hsri3d::deck_detail
