// The potential field of a scene (docs/potentials.md): the raw terms at end-point configurations and
// their normalised weighted total, so that users can plot the field the potential planners descend.
#include "Arrays.hpp"
#include "Bindings.hpp"
#include "SceneHandle.hpp"

#include "crplan/planners/PotentialPlannerSettings.hpp"
#include "crplan/potential/PotentialField.hpp"

#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <limits>

namespace crplan::python
{
    namespace
    {
        PotentialPlannerSettings settingsOf(const std::array<double, 3> &weights, const std::string &attractive,
                                            const std::string &obstacle, int k, bool thesisCompat)
        {
            PotentialPlannerSettings s;
            s.potential.weights = {weights[0], weights[1], weights[2]};
            s.potential.attractive = parseAttractiveVariant(attractive);
            s.potential.obstacle = parseObstacleVariant(obstacle);
            s.potential.k = k;
            s.thesisCompat = thesisCompat;
            // As the planners' thesis_compat parameter: the thesis' own IK (docs/planners.md §3).
            s.potential.ik = thesisCompat ? IkVariant::Thesis : IkVariant::HalfAngle;
            return s;
        }

        py::dict potentials(const SceneHandle &h, const py::object &xyz, const std::array<double, 3> &weights,
                            const std::string &attractive, const std::string &obstacle, int k, bool thesisCompat)
        {
            const ConfigurationArray in(xyz, h.scene->robot.size(), "xyz");
            const PotentialPlannerSettings settings = settingsOf(weights, attractive, obstacle, k, thesisCompat);
            const auto term = obstacleTermFor(*h.world, settings);
            const PotentialField field(h.scene->robot, h.scene->goal.xyz, *term, settings.potential,
                                       h.world->options().samplesPerSection);
            std::vector<Candidate> candidates(in.count());
            forEachPoints(in,
                          [&](std::size_t i, const Points &points)
                          {
                              candidates[i].xyz = points;
                              field.evaluate(nullptr, candidates[i]);
                          });
            {
                py::gil_scoped_release release;
                field.score(candidates);
            }
            const std::size_t n = h.scene->robot.size();
            auto valid = in.newArray<bool>({});
            auto attractiveTerm = in.newArray<double>({}), limitTerm = in.newArray<double>({});
            auto obstacleTerm = in.newArray<double>({}), total = in.newArray<double>({});
            auto skp = in.newArray<double>({py::ssize_t(n), 3});
            for (std::size_t i = 0; i < candidates.size(); ++i)
            {
                const Candidate &c = candidates[i];
                valid.mutable_data()[i] = c.valid;
                attractiveTerm.mutable_data()[i] = c.attractive;
                limitTerm.mutable_data()[i] = c.limit;
                obstacleTerm.mutable_data()[i] = c.obstacle;
                total.mutable_data()[i] = c.total;
                const double nan = std::numeric_limits<double>::quiet_NaN();
                for (std::size_t j = 0; j < n; ++j)
                {
                    double *row = skp.mutable_data() + 3 * (i * n + j);
                    const bool solved = j < c.shape.size() && std::isfinite(c.limit);
                    row[0] = solved ? c.shape[j].s : nan;
                    row[1] = solved ? c.shape[j].kappa : nan;
                    row[2] = solved ? c.shape[j].phi : nan;
                }
            }
            return py::dict(py::arg("valid") = in.perConfiguration(valid),
                            py::arg("attractive") = in.perConfiguration(attractiveTerm),
                            py::arg("limit") = in.perConfiguration(limitTerm),
                            py::arg("obstacle") = in.perConfiguration(obstacleTerm),
                            py::arg("total") = in.perConfiguration(total), py::arg("skp") = skp);
        }
    } // namespace

    void bindPotentials(py::module_ &m)
    {
        const double pi = 3.14159265358979323846;
        m.def("potentials", &potentials, py::arg("scene"), py::arg("xyz"),
              py::arg("weights") = std::array<double, 3>{std::cos(pi / 16), 0.0, std::sin(pi / 16)},
              py::arg("attractive") = "eq49", py::arg("obstacle") = "obs1", py::arg("k") = 2,
              py::arg("thesis_compat") = false,
              "The potential terms of docs/potentials.md at end-point configurations xyz (N, n, 3) or (n, 3) of "
              "the scene (array-like), towards its goal, without the GIL.\n\n"
              "weights: (alpha, beta, lambda) of the attractive, joint-limit and obstacle terms (default the "
              "thesis' reference vector); attractive: eq49 or eq50; obstacle: obs1 or obs2; k: the even exponent "
              "of eq. 55; thesis_compat: the thesis' own IK and axis-distance obstacle term.\n"
              "Returns a dict of arrays (N,) (Python scalars for one configuration (n, 3)): valid (IK "
              "solved, within limits, clear), attractive, limit, obstacle (raw terms; limit and obstacle inf "
              "when invalid), total (eq. 58-60 normalised over the given configurations, then weighted, eq. "
              "48; inf when invalid) and skp (N, n, 3), the IK's shapes (NaN where IK or limits failed).");
    }
} // namespace crplan::python
