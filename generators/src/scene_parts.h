#pragma once
// The scene generator's procedural furniture and items (scene_dataset.h), from the boxes and
// cylinders of pcl/ibs/primitives.h: each in its canonical frame (metres, z up, base centred on
// the origin, front +y), with random plausible sizes (from the narrow or the varied ranges,
// SceneDatasetParameters::furniture_sizes) and the measures placement needs (a table's knee
// space, a shelf's boards, a sofa's seat).
#include "scene_model.h"

#include <pcl/ibs/generators/scene_dataset.h>

#include <vector>

namespace pcl {
namespace ibs {
namespace scene_generator {

Model partModel(pcl::PolygonMesh mesh);
/** Box of the given size standing on z = 0. */
Model boxModel(float w, float d, float h);

struct TableShape {
  float width = 0, depth = 0, height = 0, top = 0, leg = 0, inset = 0;
  float underside() const { return height - top; }
  /** Half spans of the free space between the legs, along x and y. */
  float kneeHalfX() const { return width / 2 - inset - leg; }
  float kneeHalfY() const { return depth / 2 - inset - leg; }
};
/** A top on four legs at the corners (inset from the edges). */
Model tableModel(const TableShape& t);
TableShape randomDesk(Rng& r, FurnitureSizes s);
TableShape randomDiningTable(Rng& r, FurnitureSizes s);
TableShape randomCoffeeTable(Rng& r, FurnitureSizes s);

/** A chair facing +y: seat on four legs, back at -y. */
Model randomChair(Rng& r, FurnitureSizes s);

struct ShelfShape {
  float width = 0, depth = 0, side = 0;
  /** Height of each board's top, bottom to top; the last is the top of the shelf. */
  std::vector<float> levels;
  float board = 0;
  /** Inner span between the sides, along x. */
  float innerHalfX() const { return width / 2 - side; }
};
/** Two sides and the boards between them, open at the front and back. */
Model shelfModel(const ShelfShape& s);
ShelfShape randomShelf(Rng& r, bool low, FurnitureSizes s);

struct BedShape {
  float width = 0, length = 0, mattress_top = 0;
  Rect mattress; ///< top of the mattress
};
Model randomBed(Rng& r, BedShape& shape, FurnitureSizes s);

struct SofaShape {
  float width = 0, depth = 0, seat = 0;
  Rect seat_area; ///< between the arms, in front of the back
};
Model randomSofa(Rng& r, SofaShape& shape, FurnitureSizes s);

Model randomCabinet(Rng& r, FurnitureSizes s);
Model randomMonitor(Rng& r, FurnitureSizes s);
Model randomKeyboard(Rng& r, FurnitureSizes s);
Model randomLamp(Rng& r, FurnitureSizes s);
/** Lying flat (on a desk, a bed, another book). */
Model randomBookFlat(Rng& r, FurnitureSizes s);
/** Standing upright on a shelf board, spine along y: at most max_h tall. */
Model randomBookUpright(Rng& r, float max_h, FurnitureSizes s);
Model randomPlate(Rng& r, FurnitureSizes s);
Model randomCup(Rng& r, FurnitureSizes s);
Model randomStorageBox(Rng& r, float max_h, FurnitureSizes s);
Model randomCushion(Rng& r, FurnitureSizes s);
/** Standing upright facing +y (a frame on a desk). */
Model randomPictureFrame(Rng& r, FurnitureSizes s);
/** Flat against a wall: w along x, thickness along y, h tall. */
Model randomWallPicture(Rng& r, FurnitureSizes s);

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
