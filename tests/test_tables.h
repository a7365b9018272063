// Small lookup tables built inside a test (sigma = 1's samples), shared by the shader and frame tests.
#pragma once

#include "ilsm.h"
#include "lsm.h"
#include "raymap.h"

namespace folar::test {

struct TestTables {
  RaymapTable raymap;
  LsmTable lsm;
  IlsmTable ilsm;
};

inline TestTables buildTestTables(int raymapRes, int modelRes, float alpha = 1.0f, double sigma = 1.0) {
  RaymapParams rp;
  rp.resolution = raymapRes;
  rp.fog.alpha = alpha;
  LsmParams lp;
  lp.resolution = modelRes;
  IlsmParams ip;
  ip.resolution = modelRes;
  ip.lsm = lp;
  return {buildRaymap(rp, {2, nullptr}), buildLsm(lp, sigmaSamplesFor({sigma}, modelRes), {2, nullptr}),
          buildIlsm(ip, sigmaSamplesFor({sigma}, modelRes), {2, nullptr})};
}

}  // namespace folar::test
