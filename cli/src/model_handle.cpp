#include "model_handle.h"

#include <cmath>

#include "locogen/eval/evaluator.h"
#include "locogen/driver/pipeline.h"
#include "locogen/models/builtin.h"
#include "locogen/spec/spec_parser.h"

namespace locogen::cli {
namespace {

class BuiltinModel : public ModelHandle {
 public:
  explicit BuiltinModel(const runtime::ModelInfo& info) : info_(info) {}

  std::string name() const override { return info_.name; }

  std::vector<std::string> shape_names() const override { return {info_.shape_names.begin(), info_.shape_names.end()}; }

  std::vector<ParamDesc> params() const override {
    std::vector<ParamDesc> out;
    for (const runtime::ParameterInfo& p : info_.params) {
      out.push_back({p.name, p.unit, p.description, p.default_value, p.domain});
    }
    return out;
  }

  std::vector<QuantityDesc> quantities() const override {
    std::vector<QuantityDesc> out;
    for (const runtime::QuantityInfo& q : info_.quantities) {
      out.push_back({q.name, q.description, q.rows, q.cols, q.inputs, q.divides});
    }
    return out;
  }

  std::vector<std::string> singular_set() const override {
    return {info_.singular_set.begin(), info_.singular_set.end()};
  }

  std::optional<std::string> CheckParams(const std::vector<double>& params) const override {
    const char* msg = info_.check_params(params.data());
    if (msg == nullptr) return std::nullopt;
    return std::string(msg);
  }

  runtime::KinematicModel Kinematic(const std::vector<double>& params) override {
    return runtime::FromRegistry(info_, params);
  }

  runtime::DynamicModel Dynamic(const std::vector<double>& params) override {
    return runtime::DynamicFromRegistry(info_, params);
  }

  // The document the build emitted (the snapshot tests keep it equal to a fresh derivation's).
  std::string Latex() override { return models::BuiltinDocument(info_.name); }

  runtime::EvalResult Evaluate(const std::string& quantity, const runtime::EvalInputs& in) override {
    const runtime::QuantityInfo* q = runtime::FindQuantity(info_, quantity);
    runtime::EvalResult r;
    r.values.assign(static_cast<std::size_t>(q->rows * q->cols), 0.0);
    r.status = q->eval(in.Args(), r.values.data(), &r.determinant);
    return r;
  }

 private:
  const runtime::ModelInfo& info_;
};

class SpecModel : public ModelHandle {
 public:
  explicit SpecModel(gen::DerivedModel m) : m_(std::move(m)) {}

  std::string name() const override { return m_.spec->name; }

  std::vector<std::string> shape_names() const override {
    std::vector<std::string> out;
    for (const gen::ShapeVariable& v : m_.spec->shape) out.push_back(v.name);
    return out;
  }

  std::vector<ParamDesc> params() const override {
    std::vector<ParamDesc> out;
    for (const gen::Parameter& p : m_.spec->parameters) {
      out.push_back({p.name, p.unit, p.description, p.default_value, p.domain});
    }
    return out;
  }

  std::vector<QuantityDesc> quantities() const override {
    std::vector<QuantityDesc> out;
    for (const gen::Quantity& q : m_.quantities) {
      out.push_back({q.name, q.description, q.rows, q.cols, q.inputs, q.divides()});
    }
    return out;
  }

  std::vector<std::string> singular_set() const override {
    std::vector<std::string> out;
    for (const gen::SingularCondition& c : m_.singular_set) out.push_back(c.text);
    return out;
  }

  std::optional<std::string> CheckParams(const std::vector<double>& v) const override {
    const gen::ModelSpec& spec = *m_.spec;
    GiNaC::exmap values;
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const gen::Parameter& p = spec.parameters[k];
      if (!std::isfinite(v[k])) return "parameter '" + p.name + "' must be finite";
      if (p.domain == runtime::ParamDomain::kPositive && !(v[k] > 0)) {
        return "parameter '" + p.name + "' must be > 0";
      }
      if (p.domain == runtime::ParamDomain::kNonnegative && !(v[k] >= 0)) {
        return "parameter '" + p.name + "' must be >= 0";
      }
      values[p.symbol] = GiNaC::numeric(v[k]);
    }
    auto eval = [&](const GiNaC::ex& e) {
      const GiNaC::ex x = e.subs(values).evalf();
      return GiNaC::is_a<GiNaC::numeric>(x) ? GiNaC::ex_to<GiNaC::numeric>(x).to_double() : NAN;
    };
    for (const gen::Link& l : spec.links) {
      if (!(eval(l.length.value) > 0)) return "link '" + l.name + "': length must be > 0";
      if (!(eval(l.mass.value) >= 0)) return "link '" + l.name + "': mass must be >= 0";
      if (!(eval(l.inertia.value) >= 0)) return "link '" + l.name + "': inertia must be >= 0";
    }
    return std::nullopt;
  }

  std::string Latex() override { return gen::LatexDocument(m_, m_.spec->path); }

  runtime::DynamicModel Dynamic(const std::vector<double>& params) override {
    return runtime::DynamicFromSource(Source(params));
  }

  runtime::KinematicModel Kinematic(const std::vector<double>& params) override {
    return runtime::KinematicFromSource(Source(params));
  }

  runtime::EvalResult Evaluate(const std::string& quantity, const runtime::EvalInputs& in) override {
    return gen::EvaluateQuantity(m_, *m_.Find(quantity), in, /*digits=*/20);
  }

 private:
  // The quantities at fixed parameters, evaluated in-process (as Evaluate) for the simulators.
  runtime::QuantitySource Source(const std::vector<double>& params) {
    runtime::QuantitySource src;
    src.shape_dim = m_.spec->shape_dim();
    const gen::Quantity* basis = m_.Find(gen::QuantityId::kMomentumBasis);
    src.momentum_dim = basis ? basis->cols : 0;
    const std::size_t s = static_cast<std::size_t>(src.shape_dim), md = static_cast<std::size_t>(src.momentum_dim);
    src.find = [this, params, s, md](std::string_view name) -> runtime::BoundQuantity {
      const gen::Quantity* q = m_.Find(std::string(name));
      if (q == nullptr) return {};
      return [this, q, params, s, md](const runtime::EvalArgs& a, double* out, double* det) {
        const auto take = [](const double* v, std::size_t n) {
          return v ? std::vector<double>(v, v + n) : std::vector<double>();
        };
        runtime::EvalInputs in;
        in.shape = take(a.shape, s);
        in.theta = a.theta;
        in.params = params;
        in.shape_velocity = take(a.shape_velocity, s);
        in.shape_acceleration = take(a.shape_acceleration, s);
        in.torque = take(a.torque, s);
        in.tolerance = a.tolerance;
        in.momentum = take(a.momentum, md);
        const runtime::EvalResult v = gen::EvaluateQuantity(m_, *q, in, /*digits=*/20);
        std::copy(v.values.begin(), v.values.end(), out);
        *det = v.determinant;
        return v.status;
      };
    };
    return src;
  }

  gen::DerivedModel m_;
};

}  // namespace

std::optional<QuantityDesc> ModelHandle::FindQuantity(const std::string& n) const {
  for (const QuantityDesc& q : quantities()) {
    if (q.name == n) return q;
  }
  return std::nullopt;
}

std::unique_ptr<ModelHandle> OpenBuiltin(const std::string& name) {
  const runtime::ModelInfo* info = runtime::FindModel(models::BuiltinModels(), name);
  if (info == nullptr) return nullptr;
  return std::make_unique<BuiltinModel>(*info);
}

std::vector<std::string> BuiltinNames() {
  std::vector<std::string> out;
  for (const runtime::ModelInfo* m : models::BuiltinModels()) out.push_back(m->name);
  return out;
}

std::unique_ptr<ModelHandle> OpenSpec(const std::string& path) {
  return std::make_unique<SpecModel>(gen::DeriveSpecFile(path));
}

std::unique_ptr<ModelHandle> OpenSpecGeometry(const std::string& path) {
  return std::make_unique<SpecModel>(gen::DeriveGeometrySpecFile(path));
}

}  // namespace locogen::cli
