import { test } from "node:test";
import assert from "node:assert/strict";
import { FOOD_AWAY, FOOD_NONE, FOOD_PRESENT, FoodTimeline } from "../food.js";

test("an item is regrowing from its harvest until it regrows, present otherwise", () => {
  const meta = { food: { radius: 5, items: [[0, 0], [1, 1], [2, 2]], from_time: 1000 } };
  // Item 0 away [2000, 5000) and [7000, 9000); item 1 away [3000, 4000); item 2 never.
  const food = new FoodTimeline(meta, { item: [0, 1, 0], from: [2000, 3000, 7000], to: [5000, 4000, 9000] });
  const at = (t) => Array.from(food.at(t));
  assert.deepEqual(at(0), [FOOD_NONE, FOOD_NONE, FOOD_NONE]);   // before the energy phase
  assert.deepEqual(at(1000), [FOOD_PRESENT, FOOD_PRESENT, FOOD_PRESENT]);
  assert.deepEqual(at(2000), [FOOD_AWAY, FOOD_PRESENT, FOOD_PRESENT]);
  assert.deepEqual(at(3999), [FOOD_AWAY, FOOD_AWAY, FOOD_PRESENT]);
  assert.deepEqual(at(4000), [FOOD_AWAY, FOOD_PRESENT, FOOD_PRESENT]);
  assert.deepEqual(at(5000), [FOOD_PRESENT, FOOD_PRESENT, FOOD_PRESENT]);
  assert.deepEqual(at(8000), [FOOD_AWAY, FOOD_PRESENT, FOOD_PRESENT]);
  assert.deepEqual(at(9000), [FOOD_PRESENT, FOOD_PRESENT, FOOD_PRESENT]);
});
